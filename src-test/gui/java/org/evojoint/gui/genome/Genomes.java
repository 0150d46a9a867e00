package org.evojoint.gui.genome;

import org.evojoint.config.Connectivity;
import org.evojoint.config.EvolutionConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.evolution.Member;
import org.evojoint.genome.BitGenome;
import org.evojoint.genome.Decoder;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.genome.Phenotype;
import org.evojoint.gui.shown.ShownMember;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;

/** Hand-built genomes whose decoding is known, and members made of them. */
final class Genomes {

    /** Nodes 0-3 inputs, 4-6 hidden (h1-h3), 7-10 outputs (ow, ox, oy, oz). */
    static final GenomeLayout SMALL = new GenomeLayout(4, 4, EvolutionConfig.builder().maxHidden(3).build(),
            TrainingConfig.DEFAULT);

    private Genomes() {
    }

    /**
     * h1 is on a path iw -> h1 -> ow (kept); h2 is expressed and fed by ix but reaches no output (dropped, so its
     * link ix -> h2 is an intron); h3 is not expressed, yet its links iy -> h3 and h3 -> oy are switched on
     * (introns); iw -> ox is a kept direct link.
     */
    static BitGenome handBuilt() {
        GenomeLayout l = SMALL;
        BitGenome.Builder b = BitGenome.builder(l.length());
        b.set(l.linkBit(0, 4), true).set(l.nodeGeneStart(4), true).set(l.linkBit(4, 7), true);
        b.set(l.linkBit(1, 5), true).set(l.nodeGeneStart(5), true);
        b.set(l.linkBit(2, 6), true).set(l.linkBit(6, 9), true);
        b.set(l.linkBit(0, 8), true);
        return b.build();
    }

    /** A layout where the hidden nodes form two layers, with no skip links: many impossible cells. */
    static GenomeLayout layered(int maxHidden) {
        return new GenomeLayout(4, 4, EvolutionConfig.builder().maxHidden(maxHidden).connectivity(Connectivity.LAYERED)
                .hiddenLayers(2).build(), TrainingConfig.DEFAULT);
    }

    /** A random genome of {@code layout} decoded into a member with small deterministic weights. */
    static ShownMember randomMember(GenomeLayout layout, long seed, double density) {
        BitGenome g = layout.random(Rng.seeded(seed), density);
        return member(layout, g, seed);
    }

    static ShownMember member(GenomeLayout layout, BitGenome g, long seed) {
        Phenotype p = Decoder.decode(layout, g);
        Topology t = p.topology();
        Rng rng = Rng.seeded(seed + 1);
        double[] params = new double[t.parameterCount()];
        for (int k = 0; k < params.length; k++) {
            params[k] = 4 * (rng.nextDouble() - 0.5);
        }
        Member m = new Member(0, g, Network.of(t, params), 0.5, 1.25, 0.01, 0.02, t.hiddenCount(), t.linkCount(),
                p.epochs(), p.epochs(), p.initialStep());
        return new ShownMember(m, layout, 2, 1);
    }
}
