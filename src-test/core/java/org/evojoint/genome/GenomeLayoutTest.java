package org.evojoint.genome;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;

import org.evojoint.config.Connectivity;
import org.evojoint.config.EvolutionConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.network.Activation;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;
import org.junit.jupiter.api.Test;

/** Genome lengths by hand, gene decoding rules, and the fully connected and empty initial genomes. */
class GenomeLayoutTest {

    private static final List<Activation> ALL = List.of(Activation.LOGISTIC, Activation.TANH, Activation.IDENTITY);

    @Test
    void tableOneGenomeHasEpochGeneMatrixLinksAndHiddenMarkers() {
        // N = 28 nodes; gmlp: node j (4..27) has j possible sources, 4 + 5 + ... + 27 = 372 links;
        // 20 one-bit hidden markers; a 9-bit epoch gene
        assertThat(layout(EvolutionConfig.TABLE_I).length()).isEqualTo(9 + 372 + 20);
        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
        e.connectivity(Connectivity.LAYERED);
        // layered: 4 x 20 input-hidden + 20 x 4 hidden-output
        assertThat(layout(e.build()).length()).isEqualTo(9 + 160 + 20);
    }

    @Test
    void everythingEvolvingAddsStepTemplatesAndNeuronGenes() {
        EvolutionConfig.Builder e = allOn(20, ALL);
        // 9 epoch + 8 step + 3 x 6 gains + 372 links + 20 hidden x 2 bits (4 values: marker + 3) + 4 outputs x 2
        assertThat(layout(e.build()).length()).isEqualTo(9 + 8 + 18 + 372 + 40 + 8);
        e.connectivity(Connectivity.LAYERED);
        assertThat(layout(e.build()).length()).isEqualTo(9 + 8 + 18 + 160 + 40 + 8);
        e.activations(List.of(Activation.TANH, Activation.IDENTITY));
        // 2 templates: hidden 2 bits (3 values), outputs 1 bit, 12 gain bits
        assertThat(layout(e.build()).length()).isEqualTo(9 + 8 + 12 + 160 + 40 + 4);
        e.evolveHidden(false);
        // without markers, a hidden gene only picks one of the 2 templates
        assertThat(layout(e.build()).length()).isEqualTo(9 + 8 + 12 + 160 + 20 + 4);
    }

    @Test
    void genomeLengthEqualsAHandCountForEverySwitchCombination() {
        for (int h : new int[] {0, 1, 3, 7}) {
            for (Connectivity conn : Connectivity.values()) {
                for (int k = 1; k <= 3; k++) {
                    for (int mask = 0; mask < 64; mask++) {
                        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
                        e.maxHidden(h);
                        e.connectivity(conn);
                        e.activations(ALL.subList(0, k));
                        e.epochBits(5);
                        e.evolveLinks((mask & 1) != 0);
                        e.evolveHidden((mask & 2) != 0);
                        e.evolveEpochs((mask & 4) != 0);
                        e.evolveInitialStep((mask & 8) != 0);
                        e.evolveActivations((mask & 16) != 0);
                        e.evolveTemplates((mask & 32) != 0);

                        assertThat(layout(e.build()).length()).as("hidden %d, %s, %d templates, switches %s", h,
                                conn, k, Integer.toBinaryString(mask)).isEqualTo(handCount(e.build()));
                    }
                }
            }
        }
    }

    /** The genome length counted from the definition, with no reference to GenomeLayout. */
    private static int handCount(EvolutionConfig e) {
        int h = e.maxHidden(), k = e.activations().size(), n = 4 + h + 4;
        int links;
        if (e.connectivity() == Connectivity.LAYERED) {
            links = h == 0 ? 4 * 4 : 4 * h + h * 4;
        } else {
            links = 0;
            for (int j = 4; j < n; j++) {
                links += j;
            }
        }
        int bits = 0;
        if (e.evolveEpochs()) {
            bits += e.epochBits();
        }
        if (e.evolveInitialStep()) {
            bits += 8;
        }
        if (e.evolveTemplates()) {
            bits += 6 * k;
        }
        if (e.evolveLinks()) {
            bits += links;
        }
        int hiddenGene = e.evolveActivations() ? (e.evolveHidden() ? ceilLog2(k + 1) : ceilLog2(k)) : (e.evolveHidden() ? 1 : 0);
        int outputGene = e.evolveActivations() ? ceilLog2(k) : 0;
        return bits + h * hiddenGene + 4 * outputGene;
    }

    private static int ceilLog2(int values) {
        int b = 0;
        while ((1 << b) < values) {
            b++;
        }
        return b;
    }

    @Test
    void epochsDecodeToTheRangeRoundedToNearest() {
        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder(); // min 1, max 500, 9 bits
        GenomeLayout l = layout(e.build());
        // by hand: 1 + round(v * 499 / 511)
        assertThat(epochs(l, 9, 0)).isEqualTo(1);
        assertThat(epochs(l, 9, 1)).isEqualTo(2);     // 0.977
        assertThat(epochs(l, 9, 255)).isEqualTo(250); // 249.01
        assertThat(epochs(l, 9, 256)).isEqualTo(251); // 249.99
        assertThat(epochs(l, 9, 510)).isEqualTo(499); // 498.02
        assertThat(epochs(l, 9, 511)).isEqualTo(500);
        int prev = 0;
        for (int v = 0; v < 512; v++) {
            int ep = epochs(l, 9, v);
            assertThat(ep).isBetween(1, 500).isGreaterThanOrEqualTo(prev);
            prev = ep;
        }
        e.minEpochs(20);
        e.epochBits(2);
        GenomeLayout small = new GenomeLayout(4, 4, e.build(), training(30));
        // 20 + round(v * 10 / 3): 20, 23 (3.33), 27 (6.67), 30
        assertThat(List.of(epochs(small, 2, 0), epochs(small, 2, 1), epochs(small, 2, 2), epochs(small, 2, 3)))
                .containsExactly(20, 23, 27, 30);
    }

    @Test
    void epochsAreFixedWhenTheyDoNotEvolve() {
        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
        e.evolveEpochs(false);
        GenomeLayout l = new GenomeLayout(4, 4, e.build(), training(123));

        assertThat(l.epochs(l.random(Rng.seeded(1), 0.5))).isEqualTo(123);
    }

    @Test
    void initialStepDecodesLogarithmicallyFromOneThousandthToOne() {
        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
        e.evolveInitialStep(true);
        GenomeLayout l = layout(e.build());
        int at = e.build().epochBits(); // after the epoch gene

        assertThat(step(l, at, 0)).isCloseTo(1e-3, within(1e-18));
        assertThat(step(l, at, 85)).isCloseTo(1e-2, within(1e-17));
        assertThat(step(l, at, 170)).isCloseTo(1e-1, within(1e-16));
        assertThat(step(l, at, 255)).isEqualTo(1.0);
        double prev = 0;
        for (int v = 0; v < 256; v++) {
            double s = step(l, at, v);
            assertThat(s).isBetween(1e-3, 1.0).isGreaterThan(prev);
            prev = s;
        }
        e.evolveInitialStep(false);
        GenomeLayout fixed = layout(e.build());
        assertThat(fixed.initialStep(fixed.random(Rng.seeded(2), 0.5))).isEqualTo(0.1);
    }

    @Test
    void gainsDecodeLogarithmicallyFromAQuarterToFourPerTemplate() {
        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
        e.evolveEpochs(false);
        e.evolveTemplates(true);
        GenomeLayout l = layout(e.build());
        BitGenome.Builder b = BitGenome.builder(l.length());
        b.setBits(0, 6, 0);   // logistic
        b.setBits(6, 6, 63);  // tanh
        b.setBits(12, 6, 21); // identity: 2^(-2 + 4/3)
        BitGenome g = b.build();

        assertThat(l.gain(g, Activation.LOGISTIC)).isEqualTo(0.25);
        assertThat(l.gain(g, Activation.TANH)).isEqualTo(4.0);
        assertThat(l.gain(g, Activation.IDENTITY)).isCloseTo(Math.pow(2, -2.0 / 3), within(1e-15));
        for (int v = 0; v < 64; v++) {
            assertThat(l.gain(b.setBits(0, 6, v).build(), Activation.LOGISTIC)).isBetween(0.25, 4.0);
        }
        assertThat(layout(EvolutionConfig.TABLE_I).gain(g.toBuilder().build(), Activation.LOGISTIC))
                .as("no template genes: gain 1").isEqualTo(1.0);
    }

    @Test
    void neuronGenesWithThreeTemplates() {
        GenomeLayout l = layout(allOn(2, ALL).build());
        int hidden = 4, output = 6;
        assertThat(l.nodeGeneBits(hidden)).isEqualTo(2);
        assertThat(l.nodeGeneBits(output)).isEqualTo(2);

        // hidden: 0 unexpressed, then (v - 1) mod 3
        assertThat(activation(l, hidden, 0)).isNull();
        assertThat(activation(l, hidden, 1)).isEqualTo(Activation.LOGISTIC);
        assertThat(activation(l, hidden, 2)).isEqualTo(Activation.TANH);
        assertThat(activation(l, hidden, 3)).isEqualTo(Activation.IDENTITY);
        // outputs are always expressed: v mod 3
        assertThat(activation(l, output, 0)).isEqualTo(Activation.LOGISTIC);
        assertThat(activation(l, output, 1)).isEqualTo(Activation.TANH);
        assertThat(activation(l, output, 2)).isEqualTo(Activation.IDENTITY);
        assertThat(activation(l, output, 3)).isEqualTo(Activation.LOGISTIC);
    }

    @Test
    void neuronGenesWithTwoTemplatesAndWithoutMarkers() {
        EvolutionConfig.Builder e = allOn(2, List.of(Activation.TANH, Activation.IDENTITY));
        GenomeLayout l = layout(e.build());
        assertThat(activation(l, 4, 0)).isNull();
        assertThat(activation(l, 4, 1)).isEqualTo(Activation.TANH);
        assertThat(activation(l, 4, 2)).isEqualTo(Activation.IDENTITY);
        assertThat(activation(l, 4, 3)).isEqualTo(Activation.TANH);
        assertThat(l.nodeGeneBits(6)).isEqualTo(1);
        assertThat(activation(l, 6, 0)).isEqualTo(Activation.TANH);
        assertThat(activation(l, 6, 1)).isEqualTo(Activation.IDENTITY);

        e.evolveHidden(false);
        e.activations(ALL);
        GenomeLayout noMarkers = layout(e.build());
        // every hidden node is expressed: v mod 3
        assertThat(activation(noMarkers, 4, 0)).isEqualTo(Activation.LOGISTIC);
        assertThat(activation(noMarkers, 4, 2)).isEqualTo(Activation.IDENTITY);
        assertThat(activation(noMarkers, 4, 3)).isEqualTo(Activation.LOGISTIC);
    }

    @Test
    void withoutEvolvedActivationsTheMarkerBitExpressesTheConfiguredFunction() {
        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
        e.maxHidden(2);
        e.hiddenActivation(Activation.TANH);
        e.outputActivation(Activation.LOGISTIC);
        GenomeLayout l = layout(e.build());

        assertThat(l.nodeGeneBits(4)).isEqualTo(1);
        assertThat(activation(l, 4, 0)).isNull();
        assertThat(activation(l, 4, 1)).isEqualTo(Activation.TANH);
        assertThat(l.nodeGeneStart(6)).isEqualTo(-1);
        assertThat(l.activation(BitGenome.zeros(l.length()), 6)).isEqualTo(Activation.LOGISTIC);
        e.evolveHidden(false);
        GenomeLayout always = layout(e.build());
        assertThat(always.activation(BitGenome.zeros(always.length()), 4)).isEqualTo(Activation.TANH);
    }

    @Test
    void aSingleTemplateIsUsedByEveryNodeWhenActivationsEvolve() {
        // one template: its genes need 0 bits (outputs, and hidden nodes without markers) and decode to
        // template 0 (v = 0), not to the fixed hidden/output functions used when activations do not evolve
        EvolutionConfig.Builder e = allOn(2, List.of(Activation.TANH));
        e.hiddenActivation(Activation.LOGISTIC);
        e.outputActivation(Activation.IDENTITY);
        GenomeLayout l = layout(e.build());
        BitGenome zeros = BitGenome.zeros(l.length());

        assertThat(l.nodeGeneBits(4)).isEqualTo(1);
        assertThat(activation(l, 4, 1)).isEqualTo(Activation.TANH);
        assertThat(l.activation(zeros, 6)).as("output").isEqualTo(Activation.TANH);

        e.evolveHidden(false);
        GenomeLayout noMarkers = layout(e.build());
        assertThat(noMarkers.activation(BitGenome.zeros(noMarkers.length()), 4)).as("hidden").isEqualTo(Activation.TANH);
        assertThat(noMarkers.activation(BitGenome.zeros(noMarkers.length()), 6)).as("output").isEqualTo(Activation.TANH);
    }

    @Test
    void fullyConnectedInitialGenomeDecodesToTheFullGmlp() {
        GenomeLayout l = layout(EvolutionConfig.TABLE_I);

        Topology t = Decoder.decode(l, l.random(Rng.seeded(3), 1.0)).topology();

        assertThat(t.hiddenCount()).isEqualTo(20);
        assertThat(t.linkCount()).isEqualTo(372);
        for (int j = 4; j < 28; j++) {
            for (int i = 0; i < j; i++) {
                assertThat(t.linkIndex(i, j)).as("%d -> %d", i, j).isGreaterThanOrEqualTo(0);
            }
        }
        for (int j = 4; j < 24; j++) {
            assertThat(t.activation(j)).isEqualTo(Activation.LOGISTIC);
        }
        for (int j = 24; j < 28; j++) {
            assertThat(t.activation(j)).isEqualTo(Activation.IDENTITY);
        }
    }

    @Test
    void fullyConnectedLayeredGenomeHasOnlyAdjacentLayerLinks() {
        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
        e.connectivity(Connectivity.LAYERED);
        GenomeLayout l = layout(e.build());

        Topology t = Decoder.decode(l, l.random(Rng.seeded(4), 1.0)).topology();

        assertThat(t.hiddenCount()).isEqualTo(20);
        assertThat(t.linkCount()).isEqualTo(4 * 20 + 20 * 4);
        for (int l2 = 0; l2 < t.linkCount(); l2++) {
            int f = t.from(l2), to = t.to(l2);
            assertThat(f < 4 && to >= 4 && to < 24 || f >= 4 && f < 24 && to >= 24).as("%d -> %d", f, to).isTrue();
        }
    }

    @Test
    void hiddenLayersDivideTheHiddenNodesAndBoundTheDepth() {
        for (int h : new int[] {1, 3, 7, 20}) {
            for (Connectivity conn : Connectivity.values()) {
                for (int layers = 1; layers <= Math.min(h, 5); layers++) {
                    EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
                    e.maxHidden(h);
                    e.connectivity(conn);
                    e.hiddenLayers(layers);
                    GenomeLayout l = layout(e.build());
                    // layer sizes by hand: hidden node k is in layer floor(k layers / h), layers as equal as can be
                    int[] size = new int[layers + 2];
                    size[0] = 4;
                    size[layers + 1] = 4;
                    for (int k = 0; k < h; k++) {
                        size[1 + k * layers / h]++;
                    }
                    int links = 0;
                    for (int a = 0; a < size.length; a++) {
                        for (int b = a + 1; b < size.length; b++) {
                            links += conn == Connectivity.LAYERED && b != a + 1 ? 0 : size[a] * size[b];
                        }
                    }
                    String what = h + " hidden, " + conn + ", " + layers + " layers";
                    assertThat(l.length()).as(what).isEqualTo(9 + links + h);

                    for (int seed = 0; seed < 5; seed++) {
                        Topology t = Decoder.decode(l, l.random(Rng.seeded(seed), seed == 0 ? 1.0 : 0.6)).topology();
                        assertThat(depth(t)).as(what).isLessThanOrEqualTo(layers + 1);
                        if (seed == 0) {
                            assertThat(depth(t)).as(what).isEqualTo(layers + 1);
                        }
                    }
                }
            }
        }
    }

    @Test
    void zeroHiddenLayersLeavesTheGenomeUndivided() {
        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
        assertThat(e.build().effectiveHiddenLayers()).isEqualTo(20);
        Topology t = Decoder.decode(layout(e.build()), layout(e.build()).random(Rng.seeded(1), 1.0)).topology();
        // every hidden node feeds the next: 20 hidden levels, then outputs feeding outputs
        assertThat(depth(t)).isEqualTo(20 + 4);
        e.connectivity(Connectivity.LAYERED);
        assertThat(e.build().effectiveHiddenLayers()).isEqualTo(1);
        e.connectivity(Connectivity.GMLP);
        e.hiddenLayers(20);
        t = Decoder.decode(layout(e.build()), layout(e.build()).random(Rng.seeded(1), 1.0)).topology();
        assertThat(depth(t)).as("20 layers of one node, no output-to-output links").isEqualTo(21);
        assertThat(t.linkCount()).isEqualTo(372 - 6);
    }

    /** Activations on the longest path from an input to an output. */
    private static int depth(Topology t) {
        int[] level = new int[t.nodeCount()];
        int max = 0;
        for (int j = t.inputCount(); j < t.nodeCount(); j++) {
            for (int l = t.inStart(j); l < t.inStart(j + 1); l++) {
                level[j] = Math.max(level[j], level[t.from(l)]);
            }
            max = Math.max(max, ++level[j]);
        }
        return max;
    }

    @Test
    void densityZeroGivesNoHiddenNodes() {
        for (Connectivity conn : Connectivity.values()) {
            EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
            e.connectivity(conn);
            GenomeLayout l = layout(e.build());

            Phenotype ph = Decoder.decode(l, l.random(Rng.seeded(5), 0.0));

            assertThat(ph.hiddenNodes()).isZero();
            assertThat(ph.links()).isZero();
        }
    }

    @Test
    void learnAndTemplateGenesSitBeforeTheMatrixInTheDocumentedOrder() {
        EvolutionConfig.Builder e = allOn(2, List.of(Activation.TANH, Activation.IDENTITY));
        GenomeLayout l = layout(e.build());
        int epochBits = e.build().epochBits();

        assertThat(l.epochGeneStart()).isZero();
        assertThat(l.stepGeneStart()).isEqualTo(epochBits);
        assertThat(l.gainGeneStart(Activation.TANH)).isEqualTo(epochBits + GenomeLayout.STEP_BITS);
        assertThat(l.gainGeneStart(Activation.IDENTITY))
                .isEqualTo(epochBits + GenomeLayout.STEP_BITS + GenomeLayout.GAIN_BITS);
        assertThat(l.gainGeneStart(Activation.LOGISTIC)).as("not a template").isEqualTo(-1);
        // the first structure bit follows the last gain bit
        assertThat(l.linkBit(0, 4)).isEqualTo(epochBits + GenomeLayout.STEP_BITS + 2 * GenomeLayout.GAIN_BITS);
        // a set step gene decodes through the start it reports
        BitGenome g = BitGenome.builder(l.length()).setBits(l.stepGeneStart(), GenomeLayout.STEP_BITS, 255).build();
        assertThat(l.initialStep(g)).isCloseTo(1, within(1e-12));

        GenomeLayout plain = layout(EvolutionConfig.TABLE_I.toBuilder().evolveEpochs(false).build());
        assertThat(plain.epochGeneStart()).isEqualTo(-1);
        assertThat(plain.stepGeneStart()).isEqualTo(-1);
        assertThat(plain.gainGeneStart(Activation.LOGISTIC)).isEqualTo(-1);
    }

    private static EvolutionConfig.Builder allOn(int hidden, List<Activation> templates) {
        EvolutionConfig.Builder e = EvolutionConfig.TABLE_I.toBuilder();
        e.maxHidden(hidden);
        e.evolveInitialStep(true);
        e.evolveActivations(true);
        e.evolveTemplates(true);
        e.activations(templates);
        return e;
    }

    /**
     * Section 2.2 of the paper: "The SGA generates blueprints for a random population of ANNs". At the default
     * density the first generation's genomes (drawn as GeneticAlgorithm.start draws them) differ in structure, not
     * only in their learn parameters; at density 1 they are the fully connected genome, as Table I's "pruned down
     * from fully connected networks" has them.
     */
    @Test
    void theDefaultFirstGenerationIsARandomPopulationAndDensityOneIsFullyConnected() {
        GenomeLayout l = layout(EvolutionConfig.TABLE_I);
        Rng rng = Rng.stream(EvolutionConfig.TABLE_I.seed(), 0);
        java.util.Set<String> structures = new java.util.HashSet<>();
        java.util.Set<Integer> linkCounts = new java.util.HashSet<>();
        int population = EvolutionConfig.TABLE_I.population();
        for (int i = 0; i < population; i++) {
            BitGenome g = l.random(rng, EvolutionConfig.TABLE_I.initialDensity());
            structures.add(g.toString().substring(9)); // after the 9 learn-parameter bits
            linkCounts.add(Decoder.decode(l, g).links());
        }
        assertThat(EvolutionConfig.TABLE_I.initialDensity()).isEqualTo(0.95);
        assertThat(structures).hasSize(population);
        assertThat(linkCounts.size()).isGreaterThan(population / 2);

        Topology full = Topology.complete(4, 20, 4, Activation.LOGISTIC, Activation.IDENTITY);
        for (int i = 0; i < 5; i++) {
            Phenotype ph = Decoder.decode(l, l.random(rng, 1.0));
            assertThat(ph.links()).isEqualTo(full.linkCount());
            assertThat(ph.hiddenNodes()).isEqualTo(20);
        }
    }

    private static GenomeLayout layout(EvolutionConfig e) {
        return new GenomeLayout(4, 4, e, TrainingConfig.DEFAULT);
    }

    private static TrainingConfig training(int maxEpochs) {
        return TrainingConfig.DEFAULT.toBuilder().maxEpochs(maxEpochs).build();
    }

    private static int epochs(GenomeLayout l, int bits, int v) {
        return l.epochs(BitGenome.builder(l.length()).setBits(0, bits, v).build());
    }

    private static double step(GenomeLayout l, int at, int v) {
        return l.initialStep(BitGenome.builder(l.length()).setBits(at, 8, v).build());
    }

    private static Activation activation(GenomeLayout l, int node, int v) {
        BitGenome g = BitGenome.builder(l.length()).setBits(l.nodeGeneStart(node), l.nodeGeneBits(node), v).build();
        return l.activation(g, node);
    }
}
