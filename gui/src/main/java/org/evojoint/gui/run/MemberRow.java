package org.evojoint.gui.run;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

import org.evojoint.evolution.Generation;
import org.evojoint.evolution.Member;

/**
 * One row of the population table: a member of the current generation.
 *
 * @param rank          1 for the fittest of its generation (ties keep population order)
 * @param index         its position in the population (0-based), to find its genome and network again
 * @param fitness       its fitness (higher is better)
 * @param validationSse SSE on the validation split
 * @param validationMse MSE on the validation split
 * @param hidden        active hidden nodes
 * @param links         links
 * @param epochs        epochs trained
 */
public record MemberRow(int rank, int index, double fitness, double validationSse, double validationMse, int hidden,
                        int links, int epochs) {

    public MemberRow {
        if (rank < 1 || index < 0) {
            throw new IllegalArgumentException("a row needs a rank >= 1 and an index >= 0");
        }
    }

    /** The rows of {@code g}, fittest first. */
    public static List<MemberRow> of(Generation g) {
        List<Member> sorted = new ArrayList<>(g.members());
        sorted.sort(Comparator.comparingDouble(Member::fitness).reversed()); // stable: ties keep population order
        List<MemberRow> rows = new ArrayList<>(sorted.size());
        for (int r = 0; r < sorted.size(); r++) {
            Member m = sorted.get(r);
            rows.add(new MemberRow(r + 1, m.index(), m.fitness(), m.validationSse(), m.validationMse(), m.hidden(),
                    m.links(), m.epochs()));
        }
        return rows;
    }
}
