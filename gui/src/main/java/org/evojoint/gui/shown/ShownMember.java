package org.evojoint.gui.shown;

import java.util.Objects;

import org.evojoint.evolution.Member;
import org.evojoint.genome.GenomeLayout;

/**
 * The individual selected in a run's population, for the genome grid and the network graph.
 *
 * @param member     its genome, network and scores
 * @param layout     the genome layout of its run (which bit is which link or node gene)
 * @param generation the generation it belongs to
 * @param rank       its rank in that generation, 1 for the fittest
 */
public record ShownMember(Member member, GenomeLayout layout, int generation, int rank) {

    public ShownMember {
        Objects.requireNonNull(member, "member");
        Objects.requireNonNull(layout, "layout");
        if (generation < 0 || rank < 1) {
            throw new IllegalArgumentException("a shown member needs a generation >= 0 and a rank >= 1");
        }
    }

    /** "generation 12, rank 1", for titles. */
    public String label() {
        return "generation " + generation + ", rank " + rank;
    }
}
