package org.evojoint.gui.genome;

import static org.assertj.core.api.Assertions.assertThat;

import org.evojoint.config.EvolutionConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.genome.BitGenome;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.network.Activation;
import org.evojoint.network.Topology;
import org.junit.jupiter.api.RepeatedTest;
import org.junit.jupiter.api.RepetitionInfo;
import org.junit.jupiter.api.Test;

/** The grid's cells against hand-built genomes and against the decoder's topology. */
class GenomeGridTest {

    private final GenomeGrid grid = GenomeGrid.of(Genomes.SMALL, Genomes.handBuilt());

    @Test
    void aLinkTheDecoderKeepsIsExpressedAndOneItDropsIsDimmed() {
        Topology t = grid.phenotype().topology();

        GridCell kept = grid.cell(4, 0), dropped = grid.cell(5, 1);

        assertThat(kept.kind()).isEqualTo(GridCell.Kind.LINK);
        assertThat(kept.on()).isTrue();
        assertThat(kept.expressed()).isTrue();
        assertThat(kept.bit()).isEqualTo(Genomes.SMALL.linkBit(0, 4));
        assertThat(t.linkIndex(indexOf(t, 0), indexOf(t, 4))).isNotNegative();
        // switched on, but h2 reaches no output: the decoder drops h2 and with it the link
        assertThat(dropped.on()).isTrue();
        assertThat(dropped.expressed()).isFalse();
        assertThat(indexOf(t, 5)).isEqualTo(-1);
        // h3 is not expressed: its switched-on links are introns
        assertThat(grid.cell(9, 6).on()).isTrue();
        assertThat(grid.cell(9, 6).expressed()).isFalse();
        assertThat(grid.cell(6, 2).expressed()).isFalse();
        // a direct input-output link, and an off bit between two active nodes, which does matter
        assertThat(grid.cell(8, 0).on()).isTrue();
        assertThat(grid.cell(8, 0).expressed()).isTrue();
        assertThat(grid.cell(8, 1).on()).isFalse();
        assertThat(grid.cell(8, 1).expressed()).isTrue();
    }

    @Test
    void theDiagonalHoldsTheActivationIndexAndDimsUnexpressedAndDroppedNodes() {
        int hiddenIndex = NodeLabels.activationIndex(Genomes.SMALL.evolution().hiddenActivation());

        GridCell h1 = grid.cell(4, 4), h2 = grid.cell(5, 5), h3 = grid.cell(6, 6), ow = grid.cell(7, 7);

        assertThat(h1.kind()).isEqualTo(GridCell.Kind.NODE);
        assertThat(h1.value()).isEqualTo(hiddenIndex);
        assertThat(h1.expressed()).isTrue();
        assertThat(h1.bit()).isEqualTo(Genomes.SMALL.nodeGeneStart(4));
        assertThat(h2.on()).as("h2 is expressed").isTrue();
        assertThat(h2.value()).isEqualTo(hiddenIndex);
        assertThat(h2.expressed()).as("but dropped").isFalse();
        assertThat(h3.on()).isFalse();
        assertThat(h3.value()).isZero();
        assertThat(h3.expressed()).isFalse();
        assertThat(ow.value()).isEqualTo(NodeLabels.activationIndex(Genomes.SMALL.evolution().outputActivation()));
        assertThat(ow.expressed()).isTrue();
        assertThat(grid.cell(2, 2).kind()).isEqualTo(GridCell.Kind.INPUT);
        assertThat(grid.active(4)).isTrue();
        assertThat(grid.active(5)).isFalse();
        assertThat(grid.active(6)).isFalse();
    }

    @Test
    void aboveTheDiagonalIsEmptyAndInputsReceiveNoLinks() {
        assertThat(grid.size()).isEqualTo(11);
        assertThat(grid.cell(0, 4).kind()).isEqualTo(GridCell.Kind.EMPTY);
        assertThat(grid.cell(3, 1).kind()).as("into an input").isEqualTo(GridCell.Kind.IMPOSSIBLE);
        assertThat(grid.describe(3, 1)).endsWith("not a possible link (inputs receive no links)");
        assertThat(grid.describe(0, 4)).contains("above the diagonal");
        assertThat(grid.cell(10, 9).kind()).as("output to output in the GMLP").isEqualTo(GridCell.Kind.LINK);
    }

    @Test
    void layeredConnectivityLeavesImpossibleCellsBlank() {
        GenomeLayout l = Genomes.layered(4);
        GenomeGrid g = GenomeGrid.of(l, BitGenome.zeros(l.length()));

        // inputs 0-3, hidden 4-5 (layer 1), 6-7 (layer 2), outputs 8-11
        assertThat(g.cell(4, 0).kind()).isEqualTo(GridCell.Kind.LINK);
        assertThat(g.cell(6, 0).kind()).as("a skip link").isEqualTo(GridCell.Kind.IMPOSSIBLE);
        assertThat(g.cell(6, 4).kind()).isEqualTo(GridCell.Kind.LINK);
        assertThat(g.cell(5, 4).kind()).as("within a layer").isEqualTo(GridCell.Kind.IMPOSSIBLE);
        assertThat(g.cell(8, 0).kind()).isEqualTo(GridCell.Kind.IMPOSSIBLE);
        assertThat(g.cell(6, 0).bit()).isEqualTo(-1);
        assertThat(g.describe(6, 0)).contains("not a possible link");
    }

    @Test
    void linksThatDoNotEvolveAreFixedOnWithoutABit() {
        GenomeLayout l = new GenomeLayout(4, 4, EvolutionConfig.builder().maxHidden(2).evolveLinks(false)
                .evolveHidden(false).build(), TrainingConfig.DEFAULT);
        GenomeGrid g = GenomeGrid.of(l, BitGenome.zeros(l.length()));

        GridCell c = g.cell(5, 4);

        assertThat(c.kind()).isEqualTo(GridCell.Kind.FIXED_LINK);
        assertThat(c.on()).isTrue();
        assertThat(c.bit()).isEqualTo(-1);
        assertThat(c.expressed()).isTrue();
        assertThat(g.cell(4, 4).bit()).as("hidden nodes fixed expressed").isEqualTo(-1);
        assertThat(g.describe(5, 4)).contains("fixed on");
    }

    /** Over random genomes, the grid's expressed, switched-on links are exactly the decoder's links. */
    @RepeatedTest(20)
    void expressedLinksAreTheDecodedTopologysLinks(RepetitionInfo rep) {
        GenomeLayout l = new GenomeLayout(4, 4, EvolutionConfig.builder().maxHidden(12).evolveActivations(true)
                .build(), TrainingConfig.DEFAULT);
        GenomeGrid g = GenomeGrid.of(l, l.random(org.evojoint.random.Rng.seeded(rep.getCurrentRepetition()), 0.15));
        Topology t = g.phenotype().topology();

        int onAndExpressed = 0;
        for (int row = 0; row < g.size(); row++) {
            for (int col = 0; col < row; col++) {
                GridCell c = g.cell(row, col);
                boolean inTopology = indexOf(t, row) >= 0 && indexOf(t, col) >= 0
                        && t.linkIndex(indexOf(t, col), indexOf(t, row)) >= 0;
                assertThat(c.on() && c.expressed()).as("%s", g.describe(row, col)).isEqualTo(inTopology);
                onAndExpressed += c.on() && c.expressed() ? 1 : 0;
            }
            assertThat(g.cell(row, row).expressed()).isEqualTo(indexOf(t, row) >= 0);
        }
        assertThat(onAndExpressed).isEqualTo(t.linkCount());
    }

    @Test
    void learnGenesShowTheirBitsAndDecodedValues() {
        GenomeLayout l = new GenomeLayout(4, 4, EvolutionConfig.builder().maxHidden(2).evolveInitialStep(true)
                .evolveTemplates(true).evolveActivations(true).activations(java.util.List.of(Activation.TANH))
                .build(), TrainingConfig.DEFAULT);
        BitGenome genome = BitGenome.builder(l.length()).setBits(l.epochGeneStart(), l.evolution().epochBits(), 3)
                .build();

        GenomeGrid g = GenomeGrid.of(l, genome);

        assertThat(g.learnGenes()).extracting(LearnGene::name).containsExactly("epochs", "initial step", "gain tanh");
        LearnGene epochs = g.learnGenes().get(0);
        assertThat(epochs.bit()).isZero();
        assertThat(epochs.raw()).isEqualTo(3);
        assertThat(epochs.decoded()).isEqualTo(String.valueOf(l.epochs(genome)));
        assertThat(g.learnGenes().get(1).bit()).isEqualTo(l.stepGeneStart());
        assertThat(g.learnGenes().get(2).decoded()).isEqualTo("0.2500");

        LearnGene fixedStep = GenomeGrid.of(Genomes.SMALL, Genomes.handBuilt()).learnGenes().get(1);
        assertThat(fixedStep.evolves()).isFalse();
        assertThat(fixedStep.raw()).isEqualTo(-1);
    }

    @Test
    void describeNamesNodesBitsAndExpression() {
        assertThat(grid.describe(4, 0)).isEqualTo("iw (node 0) -> h1 (node 4): bit " + Genomes.SMALL.linkBit(0, 4)
                + ", on, expressed");
        assertThat(grid.describe(5, 1)).contains("on", "intron (h2 (node 5) is not active)");
        assertThat(grid.describe(5, 5)).contains("h2", "dropped");
        assertThat(grid.describe(6, 6)).contains("activation index 0 (not expressed)", "introns");
        assertThat(grid.label(9)).isEqualTo("oy");
    }

    @Test
    void expressedBitsCountTheActiveCellsAndLearnGenes() {
        // active: 4 inputs, h1, 4 outputs. Link bits between them: h1 has 4 sources; outputs have 4 + 1 (h1) + the
        // outputs before them: 5 + 6 + 7 + 8; h1's 1-bit marker; the epoch gene
        int links = 4 + 5 + 6 + 7 + 8;
        int expected = links + 1 + Genomes.SMALL.evolution().epochBits();

        assertThat(grid.expressedBitCount()).isEqualTo(expected);
        assertThat(grid.summary()).isEqualTo("1 of 3 hidden nodes active, 3 links, " + expected + " of "
                + Genomes.SMALL.length() + " bits expressed");
    }

    private static int indexOf(Topology t, int node) {
        for (int p = 0; p < t.nodeCount(); p++) {
            if (t.nodeId(p) == node) {
                return p;
            }
        }
        return -1;
    }
}
