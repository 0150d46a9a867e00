package org.evojoint.gui.genome;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.evojoint.genome.BitGenome;
import org.evojoint.genome.Decoder;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.genome.Phenotype;
import org.evojoint.network.Activation;
import org.evojoint.network.Topology;

/**
 * A genome as the paper's Fig. 2 draws it: an {@code N x N} Miller matrix over the nodes (inputs, hidden,
 * outputs), row = target and column = source, structure bits below the diagonal, neuron genes on it, and the learn
 * and template genes beside it. Which cells matter is read from the decoded {@link Phenotype}, never guessed: a
 * node is active when the decoder kept it, a link cell is expressed when both its nodes are active (the decoder
 * keeps exactly the switched-on links between active nodes), everything else is an intron. Immutable; cells are
 * made when asked for, so a genome of a thousand hidden nodes does not hold a million of them.
 */
public final class GenomeGrid {

    private final GenomeLayout layout;
    private final BitGenome genome;
    private final Phenotype phenotype;
    private final int n;
    private final boolean[] active;
    private final List<LearnGene> learnGenes;
    private final int expressedBits;

    private GenomeGrid(GenomeLayout layout, BitGenome genome) {
        this.layout = layout;
        this.genome = genome;
        this.phenotype = Decoder.decode(layout, genome);
        this.n = layout.nodeCount();
        this.active = new boolean[n];
        Topology t = phenotype.topology();
        for (int p = 0; p < t.nodeCount(); p++) {
            active[t.nodeId(p)] = true;
        }
        this.learnGenes = List.copyOf(readLearnGenes());
        int bits = 0;
        for (LearnGene gene : learnGenes) {
            bits += gene.bits();
        }
        for (int row = 0; row < n; row++) {
            for (int col = 0; col <= row; col++) {
                GridCell c = cellAt(row, col);
                bits += c.expressed() ? c.bits() : 0;
            }
        }
        this.expressedBits = bits;
    }

    /** The grid of {@code genome}, decoded with {@code layout}. */
    public static GenomeGrid of(GenomeLayout layout, BitGenome genome) {
        if (layout == null || genome == null) {
            throw new IllegalArgumentException("a genome grid needs a layout and a genome");
        }
        return new GenomeGrid(layout, genome);
    }

    private GridCell cellAt(int row, int col) {
        if (col > row) {
            return new GridCell(row, col, GridCell.Kind.EMPTY, false, -1, 0, -1, false);
        }
        if (col == row) {
            if (row < layout.inputCount()) {
                return new GridCell(row, col, GridCell.Kind.INPUT, true, -1, 0, -1, true);
            }
            Activation a = layout.activation(genome, row);
            int start = layout.nodeGeneStart(row);
            return new GridCell(row, col, GridCell.Kind.NODE, a != null, start, start < 0 ? 0 : layout.nodeGeneBits(row),
                    NodeLabels.activationIndex(a), active[row]);
        }
        int bit = layout.linkBit(col, row);
        boolean expressed = active[row] && active[col];
        if (bit == -1) {
            return new GridCell(row, col, GridCell.Kind.IMPOSSIBLE, false, -1, 0, -1, false);
        }
        if (bit == -2) {
            return new GridCell(row, col, GridCell.Kind.FIXED_LINK, true, -1, 0, -1, expressed);
        }
        return new GridCell(row, col, GridCell.Kind.LINK, genome.get(bit), bit, 1, -1, expressed);
    }

    private List<LearnGene> readLearnGenes() {
        List<LearnGene> genes = new ArrayList<>();
        int epochBits = layout.evolution().epochBits();
        genes.add(gene("epochs", layout.epochGeneStart(), epochBits, String.valueOf(phenotype.epochs())));
        genes.add(gene("initial step", layout.stepGeneStart(), GenomeLayout.STEP_BITS,
                String.format(Locale.ROOT, "%.4g", phenotype.initialStep())));
        if (layout.evolution().evolveTemplates()) {
            for (Activation a : layout.evolution().activations()) {
                genes.add(gene("gain " + a.label(), layout.gainGeneStart(a), GenomeLayout.GAIN_BITS,
                        String.format(Locale.ROOT, "%.4g", layout.gain(genome, a))));
            }
        }
        return genes;
    }

    private LearnGene gene(String name, int start, int bits, String decoded) {
        if (start < 0) {
            return new LearnGene(name, -1, 0, -1, decoded);
        }
        return new LearnGene(name, start, bits, genome.bits(start, bits), decoded);
    }

    /** The number of nodes {@code N}: the grid has {@code N x N} cells. */
    public int size() {
        return n;
    }

    public int inputCount() {
        return layout.inputCount();
    }

    public int outputCount() {
        return layout.outputCount();
    }

    /** The cell at {@code row} (target) and {@code column} (source). */
    public GridCell cell(int row, int column) {
        if (row < 0 || row >= n || column < 0 || column >= n) {
            throw new IndexOutOfBoundsException("cell (" + row + ", " + column + ") of a " + n + " x " + n + " grid");
        }
        return cellAt(row, column);
    }

    /** Whether the decoder kept {@code node} (inputs and outputs always; hidden nodes on an input-output path). */
    public boolean active(int node) {
        return active[node];
    }

    /** The name of {@code node} ({@link NodeLabels}). */
    public String label(int node) {
        return NodeLabels.of(node, layout.inputCount(), layout.outputCount(), n);
    }

    /** The genes before the matrix, in genome order; genes that do not evolve are listed with their fixed value. */
    public List<LearnGene> learnGenes() {
        return learnGenes;
    }

    /** What the genome expresses. */
    public Phenotype phenotype() {
        return phenotype;
    }

    public int bitCount() {
        return genome.length();
    }

    /** Bits that affect the phenotype: the evolving learn genes and the bits of expressed cells. */
    public int expressedBitCount() {
        return expressedBits;
    }

    /** One line for a title: active hidden nodes, links and expressed bits. */
    public String summary() {
        return String.format(Locale.ROOT, "%d of %d hidden nodes active, %d links, %d of %d bits expressed",
                phenotype.hiddenNodes(), layout.maxHidden(), phenotype.links(), expressedBitCount(), bitCount());
    }

    /** What the cell at {@code row}, {@code column} holds, in one line (the view's hover status). */
    public String describe(int row, int column) {
        GridCell c = cell(row, column);
        String to = label(row) + " (node " + row + ")";
        String from = label(column) + " (node " + column + ")";
        switch (c.kind()) {
            case EMPTY:
                return from + " -> " + to + ": above the diagonal, no link (the network is feed-forward)";
            case IMPOSSIBLE:
                return from + " -> " + to + ": not a possible link (" + (row < layout.inputCount()
                        ? "inputs receive no links)" : "connectivity or hidden layers rule it out)");
            case INPUT:
                return to + ": an input, no gene";
            case NODE:
                return to + ": " + geneText(c) + ", " + nodeState(row);
            default:
                String state = c.kind() == GridCell.Kind.FIXED_LINK ? "fixed on (links do not evolve)"
                        : "bit " + c.bit() + ", " + (c.on() ? "on" : "off");
                return from + " -> " + to + ": " + state + ", " + (c.expressed() ? "expressed" : "intron ("
                        + (active[row] ? from : to) + " is not active)");
        }
    }

    private String geneText(GridCell c) {
        Activation a = layout.activation(genome, c.row());
        String f = a == null ? "not expressed" : a.label();
        if (c.bit() < 0) {
            return "activation index " + c.value() + " (" + f + ", fixed)";
        }
        String bits = c.bits() == 1 ? "bit " + c.bit() : "bits " + c.bit() + "-" + (c.bit() + c.bits() - 1);
        return "activation index " + c.value() + " (" + f + "), " + bits + " = " + genome.bits(c.bit(), c.bits());
    }

    private String nodeState(int node) {
        if (active[node]) {
            return "active";
        }
        return layout.activation(genome, node) == null ? "its links are introns"
                : "expressed but on no input-to-output path: dropped, its links are introns";
    }
}
