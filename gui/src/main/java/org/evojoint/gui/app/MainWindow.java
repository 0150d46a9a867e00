package org.evojoint.gui.app;

import javafx.scene.Parent;
import javafx.scene.control.Menu;
import javafx.scene.control.MenuBar;
import javafx.scene.control.MenuItem;
import javafx.scene.control.TabPane;
import javafx.scene.layout.BorderPane;
import javafx.stage.Stage;

import org.evojoint.gui.workspace.Workspace;

/** The main window's content: the menu bar over one tab per view. */
public final class MainWindow {

    private final Workspace workspace;
    private final Stage stage;
    private final BorderPane root = new BorderPane();
    private final TabPane tabs = new TabPane();

    public MainWindow(Workspace workspace, Stage stage) {
        this.workspace = workspace;
        this.stage = stage;
        tabs.setTabClosingPolicy(TabPane.TabClosingPolicy.UNAVAILABLE);
        root.setTop(menuBar());
        root.setCenter(tabs);
    }

    private MenuBar menuBar() {
        MenuItem quit = new MenuItem("Quit");
        quit.setId("quit");
        quit.setOnAction(e -> stage.close());
        Menu file = new Menu("File", null, quit);
        return new MenuBar(file, new Menu("Run"), new Menu("View"), new Menu("Help"));
    }

    public Parent root() {
        return root;
    }

    public TabPane tabs() {
        return tabs;
    }

    public Workspace workspace() {
        return workspace;
    }
}
