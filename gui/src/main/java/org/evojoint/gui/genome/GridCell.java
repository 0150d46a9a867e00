package org.evojoint.gui.genome;

/**
 * One cell of the Miller-matrix grid: row {@code row} is the target node, column {@code column} the source, so
 * links sit below the diagonal and each node's gene on it, as in the paper's Fig. 2.
 *
 * @param row       the target node (genome node index)
 * @param column    the source node
 * @param kind      what the cell holds
 * @param on        a link: switched on (fixed links always are); a node: expressed (it has an activation)
 * @param bit       the cell's first genome bit, -1 when it has none (impossible or fixed links, fixed genes)
 * @param bits      how many bits the cell holds (1 for a link, the gene's width for a node, 0 when none)
 * @param value     a node's activation index (0 not expressed, else {@link NodeLabels#activationIndex}); -1 for
 *                  links and inputs
 * @param expressed whether the cell affects the decoded phenotype: a link between two active nodes, an active
 *                  node's gene; false for introns and the genes of unexpressed or disconnected nodes
 */
public record GridCell(int row, int column, Kind kind, boolean on, int bit, int bits, int value, boolean expressed) {

    /** What a cell of the grid holds. */
    public enum Kind {
        /** Above the diagonal: a feed-forward network has no link there. */
        EMPTY,
        /** Below the diagonal, but connectivity or hidden layers rule the link out: no bit. */
        IMPOSSIBLE,
        /** A link with its structure bit. */
        LINK,
        /** A link present in every genome (structure bits do not evolve): no bit. */
        FIXED_LINK,
        /** The diagonal of an input node: inputs have no gene. */
        INPUT,
        /** The diagonal of a hidden or output node: its neuron gene, the activation index. */
        NODE
    }

    public GridCell {
        if (row < 0 || column < 0 || kind == null || bit < -1 || bits < 0) {
            throw new IllegalArgumentException("a grid cell needs a row, a column, a kind and a bit >= -1");
        }
    }

    /** Whether the cell is a link, evolved or fixed. */
    public boolean isLink() {
        return kind == Kind.LINK || kind == Kind.FIXED_LINK;
    }
}
