package org.evojoint.genome;

import java.util.List;

import org.evojoint.config.EvolutionConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.network.Activation;
import org.evojoint.random.Rng;

/**
 * Where each gene sits in the linearised Modified Miller Matrix genome, and what it means.
 *
 * <p>The network has {@code N = inputs + maxHidden + outputs} potential nodes ordered inputs, hidden, outputs.
 * The genome is, in order:
 * <ol>
 *   <li><b>learn parameters</b>: the number of training epochs ({@code epochBits} bits, when epochs evolve) and
 *       RPROP's initial step (8 bits, when it evolves);</li>
 *   <li><b>activation-function template parameters</b>: a 6-bit gain per template, when templates evolve;</li>
 *   <li>the <b>matrix</b>, row by row for each non-input node {@code j}: one <b>structure bit</b> per possible
 *       link from a lower-numbered node {@code i < j} (inputs receive none), then node {@code j}'s
 *       <b>neuron gene</b>, the diagonal entry: its activation-function index, 0 meaning "not expressed" (the
 *       marker), for hidden nodes; outputs are always expressed.</li>
 * </ol>
 * Genes for features that do not evolve are left out and take fixed values: every possible link present,
 * every hidden node expressed, {@code training.maxEpochs} epochs, {@code training.initialStep}, gain 1, the
 * configured hidden and output activation functions.
 *
 * <p>Decoding rules, for genes that exist: epochs {@code = minEpochs + round(v (maxEpochs - minEpochs) /
 * (2^bits - 1))}; initial step {@code = 10^(-3 + 3 v / 255)}, from 0.001 to 1; gain {@code = 2^(-2 + 4 v / 63)},
 * from 1/4 to 4. A hidden neuron gene of {@code b = ceil(log2(K + 1))} bits with value {@code v} is unexpressed
 * for {@code v = 0} and otherwise uses template {@code (v - 1) mod K}; without evolved activations it is a
 * single marker bit. An output's gene ({@code ceil(log2 K)} bits) uses template {@code v mod K}.
 */
public final class GenomeLayout {

    public static final int STEP_BITS = 8;
    public static final int GAIN_BITS = 6;

    private final int inputs, outputs, maxHidden, nodes;
    private final int hiddenLayers;
    private final EvolutionConfig evo;
    private final TrainingConfig training;
    private final int epochStart, stepStart;
    private final int[] gainStart; // per template, -1 when fixed
    private final int[][] linkBit; // [target][source] -> position, -1 impossible, -2 fixed present
    private final int[] nodeGeneStart, nodeGeneBits; // per node; -1 when fixed
    private final int length;

    public GenomeLayout(int inputs, int outputs, EvolutionConfig evo, TrainingConfig training) {
        this.inputs = inputs;
        this.outputs = outputs;
        this.maxHidden = evo.maxHidden();
        this.nodes = inputs + maxHidden + outputs;
        this.hiddenLayers = evo.effectiveHiddenLayers();
        this.evo = evo;
        this.training = training;
        int pos = 0;
        epochStart = evo.evolveEpochs() ? pos : -1;
        if (evo.evolveEpochs()) {
            pos += evo.epochBits();
        }
        stepStart = evo.evolveInitialStep() ? pos : -1;
        if (evo.evolveInitialStep()) {
            pos += STEP_BITS;
        }
        List<Activation> templates = evo.activations();
        gainStart = new int[Activation.values().length];
        java.util.Arrays.fill(gainStart, -1);
        if (evo.evolveTemplates()) {
            for (Activation a : templates) {
                gainStart[a.ordinal()] = pos;
                pos += GAIN_BITS;
            }
        }
        linkBit = new int[nodes][];
        nodeGeneStart = new int[nodes];
        nodeGeneBits = new int[nodes];
        java.util.Arrays.fill(nodeGeneStart, -1);
        int k = templates.size();
        for (int j = inputs; j < nodes; j++) {
            linkBit[j] = new int[j];
            for (int i = 0; i < j; i++) {
                if (!possible(i, j)) {
                    linkBit[j][i] = -1;
                } else if (evo.evolveLinks()) {
                    linkBit[j][i] = pos++;
                } else {
                    linkBit[j][i] = -2;
                }
            }
            int bits = 0;
            if (isHidden(j)) {
                if (evo.evolveActivations()) {
                    bits = evo.evolveHidden() ? bitsFor(k + 1) : bitsFor(k);
                } else if (evo.evolveHidden()) {
                    bits = 1;
                }
            } else if (evo.evolveActivations()) {
                bits = bitsFor(k);
            }
            if (bits > 0) {
                nodeGeneStart[j] = pos;
                nodeGeneBits[j] = bits;
                pos += bits;
            }
        }
        length = pos;
    }

    private static int bitsFor(int values) {
        return values <= 1 ? 0 : 32 - Integer.numberOfLeadingZeros(values - 1);
    }

    /**
     * Whether the genome can express a link {@code i -> j}: by connectivity and hidden layers. Inputs are layer
     * 0, hidden node {@code h} (counted from 0) is in layer {@code 1 + floor(h L / maxHidden)} of the {@code L}
     * hidden layers, outputs are layer {@code L + 1}. The undivided GMLP allows every forward link, output to
     * output included.
     */
    public boolean possible(int i, int j) {
        if (j < inputs || i >= j) {
            return false;
        }
        if (!evo.layered() && evo.hiddenLayers() == 0) {
            return true;
        }
        int li = layer(i), lj = layer(j);
        if (evo.layered()) {
            // adjacent layers; without hidden nodes the inputs feed the outputs
            return lj == li + 1 || maxHidden == 0 && li == 0 && lj == hiddenLayers + 1;
        }
        return li < lj;
    }

    /** The layer of {@code node} as {@link #possible} counts them. */
    public int layer(int node) {
        if (node < inputs) {
            return 0;
        }
        if (isHidden(node)) {
            return 1 + (node - inputs) * hiddenLayers / maxHidden;
        }
        return hiddenLayers + 1;
    }

    public boolean isHidden(int node) {
        return node >= inputs && node < nodes - outputs;
    }

    public int length() {
        return length;
    }

    public int nodeCount() {
        return nodes;
    }

    public int inputCount() {
        return inputs;
    }

    public int outputCount() {
        return outputs;
    }

    public int maxHidden() {
        return maxHidden;
    }

    public EvolutionConfig evolution() {
        return evo;
    }

    public TrainingConfig training() {
        return training;
    }

    /** The position of the structure bit of {@code i -> j}; -1 if that link is impossible, -2 if fixed present. */
    public int linkBit(int i, int j) {
        return j < inputs || i >= j ? -1 : linkBit[j][i];
    }

    /** The first bit of the epochs gene ({@link EvolutionConfig#epochBits()} bits), or -1 when epochs do not evolve. */
    public int epochGeneStart() {
        return epochStart;
    }

    /** The first bit of the initial-step gene ({@link #STEP_BITS} bits), or -1 when the step does not evolve. */
    public int stepGeneStart() {
        return stepStart;
    }

    /**
     * The first bit of template {@code a}'s gain gene ({@link #GAIN_BITS} bits), or -1 when templates do not evolve
     * or {@code a} is not one of them.
     */
    public int gainGeneStart(Activation a) {
        return gainStart[a.ordinal()];
    }

    public int nodeGeneStart(int node) {
        return nodeGeneStart[node];
    }

    public int nodeGeneBits(int node) {
        return nodeGeneBits[node];
    }

    /** Whether link {@code i -> j} is switched on in {@code g} (structure only; expression is decoded apart). */
    public boolean linkOn(BitGenome g, int i, int j) {
        if (j < inputs || i >= j) {
            return false;
        }
        int b = linkBit[j][i];
        return b == -2 || b >= 0 && g.get(b);
    }

    /** The activation of node {@code j} in {@code g}, or null when the hidden node is not expressed. */
    public Activation activation(BitGenome g, int j) {
        List<Activation> templates = evo.activations();
        if (nodeGeneStart[j] < 0) {
            if (evo.evolveActivations()) {
                return templates.get(0); // a single template: a 0-bit gene, v = 0
            }
            return isHidden(j) ? evo.hiddenActivation() : evo.outputActivation();
        }
        int v = g.bits(nodeGeneStart[j], nodeGeneBits[j]);
        if (isHidden(j)) {
            if (!evo.evolveActivations()) {
                return v == 0 ? null : evo.hiddenActivation();
            }
            if (evo.evolveHidden()) {
                return v == 0 ? null : templates.get((v - 1) % templates.size());
            }
            return templates.get(v % templates.size());
        }
        return templates.get(v % templates.size());
    }

    public int epochs(BitGenome g) {
        if (epochStart < 0) {
            return training.maxEpochs();
        }
        int max = (1 << evo.epochBits()) - 1;
        int v = g.bits(epochStart, evo.epochBits());
        return evo.minEpochs() + (int) Math.round(v * (double) (training.maxEpochs() - evo.minEpochs()) / max);
    }

    public double initialStep(BitGenome g) {
        if (stepStart < 0) {
            return training.rprop().initialStep();
        }
        return Math.pow(10, -3 + 3.0 * g.bits(stepStart, STEP_BITS) / ((1 << STEP_BITS) - 1));
    }

    public double gain(BitGenome g, Activation a) {
        int s = gainStart[a.ordinal()];
        if (s < 0) {
            return 1;
        }
        return Math.pow(2, -2 + 4.0 * g.bits(s, GAIN_BITS) / ((1 << GAIN_BITS) - 1));
    }

    /**
     * A random initial genome: learn and template genes uniform; each structure bit set with probability
     * {@code density}; each hidden node expressed with probability {@code density} (with a uniformly chosen
     * template when activations evolve); outputs' templates uniform.
     */
    public BitGenome random(Rng rng, double density) {
        BitGenome.Builder b = BitGenome.builder(length);
        int firstMatrixBit = length;
        for (int j = inputs; j < nodes; j++) {
            for (int i = 0; i < j; i++) {
                if (linkBit[j][i] >= 0) {
                    firstMatrixBit = Math.min(firstMatrixBit, linkBit[j][i]);
                }
            }
            if (nodeGeneStart[j] >= 0) {
                firstMatrixBit = Math.min(firstMatrixBit, nodeGeneStart[j]);
            }
        }
        for (int i = 0; i < firstMatrixBit; i++) {
            b.set(i, rng.nextBoolean());
        }
        int k = evo.activations().size();
        for (int j = inputs; j < nodes; j++) {
            for (int i = 0; i < j; i++) {
                if (linkBit[j][i] >= 0) {
                    b.set(linkBit[j][i], rng.nextDouble() < density);
                }
            }
            if (nodeGeneStart[j] < 0) {
                continue;
            }
            int bits = nodeGeneBits[j];
            if (isHidden(j)) {
                if (!evo.evolveActivations()) {
                    b.setBits(nodeGeneStart[j], bits, rng.nextDouble() < density ? 1 : 0);
                } else if (evo.evolveHidden()) {
                    boolean on = rng.nextDouble() < density;
                    b.setBits(nodeGeneStart[j], bits, on ? 1 + rng.nextInt(k) : 0);
                } else {
                    b.setBits(nodeGeneStart[j], bits, rng.nextInt(k));
                }
            } else {
                b.setBits(nodeGeneStart[j], bits, rng.nextInt(k));
            }
        }
        return b.build();
    }
}
