package org.evojoint.gui.genome;

import javafx.geometry.Orientation;
import javafx.scene.Node;
import javafx.scene.control.SplitPane;

import org.evojoint.gui.workspace.Workspace;

/**
 * The selected individual side by side: its genome grid on the left, its network graph on the right, divided by a
 * movable split. For a window that shows both in one tab; each pane also stands alone.
 */
public final class GenomeView {

    private final GenomeGridPane grid;
    private final NetworkGraphPane graph;
    private final SplitPane root;

    public GenomeView(Workspace workspace) {
        this.grid = new GenomeGridPane(workspace);
        this.graph = new NetworkGraphPane(workspace);
        this.root = new SplitPane(grid.node(), graph.node());
        root.setOrientation(Orientation.HORIZONTAL);
        root.setDividerPositions(0.5);
        root.setId("genome-view");
    }

    public Node node() {
        return root;
    }

    public GenomeGridPane grid() {
        return grid;
    }

    public NetworkGraphPane graph() {
        return graph;
    }
}
