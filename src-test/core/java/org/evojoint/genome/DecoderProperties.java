package org.evojoint.genome;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.config.Connectivity;
import org.evojoint.config.EvolutionConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.network.Activation;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.DoubleRange;

/**
 * Any bit string decodes to a valid, minimal, complete phenotype: exactly the expressed hidden nodes on an
 * input-to-output path (found by the test's own graph search), and every switched-on link between them.
 */
class DecoderProperties {

    @Property(tries = 400, seed = "20260601")
    void anyBitStringDecodesToTheExactPrunedNetwork(@ForAll("layouts") GenomeLayout layout, @ForAll long bitsSeed,
                                                    @ForAll @DoubleRange(min = 0, max = 1) double density) {
        BitGenome g = randomBits(layout.length(), density, Rng.seeded(bitsSeed));

        Phenotype ph = Decoder.decode(layout, g);

        Topology t = ph.topology();
        int n = layout.nodeCount(), in = layout.inputCount(), out = layout.outputCount();
        assertThat(t.inputCount()).isEqualTo(in);
        assertThat(t.outputCount()).isEqualTo(out);
        // node ids: genome indices, increasing; inputs and outputs always present
        for (int j = 0; j < t.nodeCount(); j++) {
            if (j > 0) {
                assertThat(t.nodeId(j)).isGreaterThan(t.nodeId(j - 1));
            }
        }
        for (int i = 0; i < in; i++) {
            assertThat(t.nodeId(i)).isEqualTo(i);
        }
        for (int k = 0; k < out; k++) {
            assertThat(t.nodeId(t.nodeCount() - out + k)).isEqualTo(n - out + k);
        }
        // every link goes forward into a non-input node and is switched on in the genome
        for (int l = 0; l < t.linkCount(); l++) {
            assertThat(t.from(l)).isLessThan(t.to(l));
            assertThat(t.to(l)).isGreaterThanOrEqualTo(in);
            assertThat(layout.linkOn(g, t.nodeId(t.from(l)), t.nodeId(t.to(l)))).isTrue();
            assertThat(layout.possible(t.nodeId(t.from(l)), t.nodeId(t.to(l)))).isTrue();
        }
        // the phenotype's hidden nodes are exactly the active ones of the genome
        boolean[] active = GenomeGraph.activeNodes(layout, g);
        List<Integer> expectedIds = new ArrayList<>();
        for (int j = 0; j < n; j++) {
            if (active[j]) {
                expectedIds.add(j);
            }
        }
        List<Integer> ids = new ArrayList<>();
        for (int j = 0; j < t.nodeCount(); j++) {
            ids.add(t.nodeId(j));
        }
        assertThat(ids).isEqualTo(expectedIds);
        // and each is expressed, fed from an input and feeding an output within the phenotype itself
        boolean[][] reach = GenomeGraph.reach(t);
        for (int j = in; j < t.nodeCount() - out; j++) {
            assertThat(layout.activation(g, t.nodeId(j))).as("hidden %d is expressed", t.nodeId(j)).isNotNull();
            assertThat(reach[0][j]).as("hidden %d is reached from an input", t.nodeId(j)).isTrue();
            assertThat(reach[1][j]).as("hidden %d reaches an output", t.nodeId(j)).isTrue();
        }
        // every switched-on link between active nodes is kept
        int expectedLinks = 0;
        for (int j = in; j < n; j++) {
            for (int i = 0; i < j; i++) {
                if (active[i] && active[j] && layout.linkOn(g, i, j)) {
                    expectedLinks++;
                    assertThat(t.linkIndex(ids.indexOf(i), ids.indexOf(j))).as("link %d -> %d", i, j)
                            .isGreaterThanOrEqualTo(0);
                }
            }
        }
        assertThat(t.linkCount()).isEqualTo(expectedLinks);
        // activations, gains and learn parameters come from the genes
        for (int j = in; j < t.nodeCount(); j++) {
            Activation a = layout.activation(g, t.nodeId(j));
            assertThat(t.activation(j)).isEqualTo(a);
            assertThat(t.gain(j)).isEqualTo(layout.gain(g, a));
        }
        assertThat(ph.epochs()).isEqualTo(layout.epochs(g))
                .isBetween(layout.evolution().minEpochs(), layout.training().maxEpochs());
        assertThat(ph.initialStep()).isEqualTo(layout.initialStep(g));
        // deterministic
        assertThat(Decoder.decode(layout, BitGenome.parse(g.toString()))).isEqualTo(ph);
    }

    @Property(tries = 200, seed = "20260602")
    void everyGenePositionIsUsedExactlyOnce(@ForAll("layouts") GenomeLayout layout) {
        int[] uses = new int[layout.length()];
        EvolutionConfig e = layout.evolution();
        int pos = 0;
        if (e.evolveEpochs()) {
            pos += e.epochBits();
        }
        if (e.evolveInitialStep()) {
            pos += GenomeLayout.STEP_BITS;
        }
        if (e.evolveTemplates()) {
            pos += GenomeLayout.GAIN_BITS * e.activations().size();
        }
        for (int i = 0; i < pos; i++) {
            uses[i]++;
        }
        int last = pos - 1;
        for (int j = layout.inputCount(); j < layout.nodeCount(); j++) {
            for (int i = 0; i < j; i++) {
                int b = layout.linkBit(i, j);
                if (b >= 0) {
                    assertThat(b).as("row-major order").isGreaterThan(last);
                    last = b;
                    uses[b]++;
                }
                assertThat(b >= 0 || b == -2).isEqualTo(layout.possible(i, j));
            }
            if (layout.nodeGeneStart(j) >= 0) {
                assertThat(layout.nodeGeneStart(j)).as("the diagonal follows the row's links").isGreaterThan(last);
                for (int k = 0; k < layout.nodeGeneBits(j); k++) {
                    uses[layout.nodeGeneStart(j) + k]++;
                }
                last = layout.nodeGeneStart(j) + layout.nodeGeneBits(j) - 1;
            }
        }
        for (int i = 0; i < uses.length; i++) {
            assertThat(uses[i]).as("uses of bit %d", i).isEqualTo(1);
        }
    }

    @Property(tries = 100, seed = "20260603")
    void randomInitialGenomesDecodeAndRespectTheirDensity(@ForAll("layouts") GenomeLayout layout,
                                                          @ForAll long seed) {
        BitGenome full = layout.random(Rng.seeded(seed), 1.0), empty = layout.random(Rng.seeded(seed), 0.0);

        Topology tf = Decoder.decode(layout, full).topology(), te = Decoder.decode(layout, empty).topology();

        int possible = 0;
        for (int j = layout.inputCount(); j < layout.nodeCount(); j++) {
            for (int i = 0; i < j; i++) {
                possible += layout.possible(i, j) ? 1 : 0;
            }
        }
        boolean anyHidden = layout.maxHidden() > 0;
        // density 1: every node and link; a layered net without hidden nodes links inputs to outputs
        assertThat(tf.hiddenCount()).isEqualTo(layout.maxHidden());
        assertThat(tf.linkCount()).isEqualTo(possible);
        // density 0: no hidden node (when markers evolve), no link (when links evolve)
        if (layout.evolution().evolveHidden()) {
            assertThat(te.hiddenCount()).isZero();
        }
        if (layout.evolution().evolveLinks()) {
            assertThat(te.linkCount()).isZero();
        } else if (!layout.evolution().evolveHidden() || !anyHidden) {
            assertThat(te.linkCount()).isEqualTo(possible);
        }
    }

    static BitGenome randomBits(int length, double density, Rng rng) {
        BitGenome.Builder b = BitGenome.builder(length);
        for (int i = 0; i < length; i++) {
            b.set(i, rng.nextDouble() < density);
        }
        return b.build();
    }

    @Provide
    Arbitrary<GenomeLayout> layouts() {
        Arbitrary<List<Activation>> templates = Arbitraries.of(Activation.class).list().uniqueElements()
                .ofMinSize(1).ofMaxSize(3);
        return Combinators.combine(Arbitraries.integers().between(0, 8), Arbitraries.of(Connectivity.class),
                Arbitraries.of(true, false).list().ofSize(6), templates, Arbitraries.integers().between(1, 10),
                Arbitraries.integers().between(0, 500), Arbitraries.of(Activation.class),
                Arbitraries.of(Activation.class))
                .as((hidden, conn, on, acts, bits, minEpochs, ha, oa) -> {
                    EvolutionConfig.Builder e = EvolutionConfig.builder();
                    e.maxHidden(hidden);
                    e.connectivity(conn);
                    e.evolveLinks(on.get(0));
                    e.evolveHidden(on.get(1));
                    e.evolveEpochs(on.get(2));
                    e.evolveInitialStep(on.get(3));
                    e.evolveActivations(on.get(4));
                    e.evolveTemplates(on.get(5));
                    e.activations(acts);
                    e.epochBits(bits);
                    e.minEpochs(minEpochs);
                    e.hiddenActivation(ha);
                    e.outputActivation(oa);
                    return new GenomeLayout(4, 4, e.build(), TrainingConfig.DEFAULT);
                });
    }
}
