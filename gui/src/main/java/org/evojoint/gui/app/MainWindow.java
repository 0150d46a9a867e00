package org.evojoint.gui.app;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;

import javafx.geometry.Insets;
import javafx.scene.Node;
import javafx.scene.Parent;
import javafx.scene.control.Label;
import javafx.scene.control.Tab;
import javafx.scene.control.TabPane;
import javafx.scene.input.TransferMode;
import javafx.scene.layout.BorderPane;
import javafx.stage.Stage;

import org.evojoint.gui.workspace.Workspace;

/**
 * The main window's content: the menu bar, one tab per view, and a status bar with the last message or error.
 * Views are added with {@link #addView}; the View menu follows the tabs. A file dropped on the window opens.
 * Closing the window (its close button or File, Quit) asks before unsaved changes are lost and before a running
 * evolution is stopped.
 */
public final class MainWindow {

    /** The window's default size, reduced to the screen when it is smaller. */
    public static final double WIDTH = 1280, HEIGHT = 800;
    public static final double MIN_WIDTH = 800, MIN_HEIGHT = 560;

    private final MainViewModel model;
    private final Stage stage;
    private final Consumer<String> documentOpener;
    private final BorderPane root = new BorderPane();
    private final TabPane tabs = new TabPane();
    private final Label status = new Label();
    private final List<Runnable> pendingEditCommitters = new ArrayList<>();

    /** The application's window: dialogs of JavaFX, recent files in the user's configuration directory. */
    public MainWindow(Workspace workspace, Stage stage) {
        this(workspace, stage, null);
    }

    private MainWindow(Workspace workspace, Stage stage, Consumer<String> documentOpener) {
        this(workspace, new FxDialogs(stage), stage, documentOpener);
    }

    private MainWindow(Workspace workspace, FxDialogs dialogs, Stage stage, Consumer<String> documentOpener) {
        this(MainViewModel.forApplication(workspace, dialogs), dialogs, stage, documentOpener);
    }

    /**
     * @param model          the document logic
     * @param dialogs        how the menus ask for files and directories (the model asks through its own)
     * @param documentOpener opens a URI in the desktop's browser (the application's HostServices), or null
     */
    public MainWindow(MainViewModel model, Dialogs dialogs, Stage stage, Consumer<String> documentOpener) {
        this.model = model;
        this.stage = stage;
        this.documentOpener = documentOpener;
        tabs.setTabClosingPolicy(TabPane.TabClosingPolicy.UNAVAILABLE);
        root.setTop(new MainMenus(this, model, dialogs).build());
        root.setCenter(tabs);
        root.setBottom(statusBar());
        root.setPrefSize(WIDTH, HEIGHT);
        stage.titleProperty().bind(model.titleProperty().concat(" - evojoint"));
        stage.setMinWidth(MIN_WIDTH);
        stage.setMinHeight(MIN_HEIGHT);
        acceptDroppedFiles();
        stage.setOnCloseRequest(e -> {
            if (!model.mayQuit()) {
                e.consume();
            }
        });
    }

    /** The application's window with the desktop's browser for Help, Documentation. */
    public static MainWindow forApplication(Workspace workspace, Stage stage, Consumer<String> documentOpener) {
        return new MainWindow(workspace, stage, documentOpener);
    }

    /** A file or run directory dropped on the window opens as File, Open would open it. */
    private void acceptDroppedFiles() {
        root.setOnDragOver(e -> {
            if (e.getDragboard().hasFiles() && e.getDragboard().getFiles().size() == 1) {
                e.acceptTransferModes(TransferMode.COPY, TransferMode.LINK);
            }
            e.consume();
        });
        root.setOnDragDropped(e -> {
            boolean done = e.getDragboard().hasFiles() && e.getDragboard().getFiles().size() == 1;
            if (done) {
                model.open(e.getDragboard().getFiles().get(0).toPath());
            }
            e.setDropCompleted(done);
            e.consume();
        });
    }

    private Node statusBar() {
        status.setId("status");
        status.textProperty().bind(model.statusProperty());
        status.setMaxWidth(Double.MAX_VALUE);
        status.setPadding(new Insets(3, 8, 3, 8));
        model.statusIsErrorProperty().addListener((o, was, error) -> styleStatus(error));
        styleStatus(model.statusIsErrorProperty().get());
        BorderPane bar = new BorderPane(status);
        bar.setStyle("-fx-border-color: derive(-fx-base, -20%) transparent transparent transparent;");
        return bar;
    }

    private void styleStatus(boolean error) {
        status.setStyle(error ? "-fx-text-fill: #b00020;" : "");
    }

    /**
     * Adds a view as the last tab (and as an item of the View menu).
     *
     * @param title the tab's text ("Setup")
     * @param id    a short stable name ("setup"): the node id of the tab, its View menu item ({@code view-<id>}) and
     *              its screenshot ({@code docs/images/<id>.png})
     * @param node  the view
     * @return the tab
     */
    public Tab addView(String title, String id, Node node) {
        if (id == null || !id.matches("[a-z0-9-]+")) {
            throw new IllegalArgumentException("a view id is lower-case letters, digits and dashes: " + id);
        }
        if (tabs.getTabs().stream().anyMatch(t -> id.equals(t.getId()))) {
            throw new IllegalArgumentException("a view with the id " + id + " is already in the window");
        }
        Tab tab = new Tab(title, node);
        tab.setId(id);
        tabs.getTabs().add(tab);
        return tab;
    }

    /**
     * Registers what commits a view's half-typed edit (a text field left without Enter), which every menu command
     * runs first: menu items take no focus, so without it Save or Start would miss the value on screen.
     */
    public void addPendingEditCommitter(Runnable committer) {
        pendingEditCommitters.add(committer);
    }

    /** Commits every view's half-typed edit (see {@link #addPendingEditCommitter}). */
    public void commitPendingEdits() {
        pendingEditCommitters.forEach(Runnable::run);
    }

    /** File, Quit: closes the window unless the user cancels at unsaved changes or at a run still running. */
    public boolean quit() {
        if (!model.mayQuit()) {
            return false;
        }
        stage.close();
        return true;
    }

    /** The user guide, {@code docs/gui.md} of the checkout the application runs from, if it is there. */
    static Optional<Path> documentation() {
        return Samples.projectDirectory().map(r -> r.resolve("docs").resolve("gui.md")).filter(Files::isRegularFile);
    }

    /** Help, Documentation: opens the user guide in the browser when possible, and says where it is. */
    void openDocumentation() {
        Optional<Path> docs = documentation();
        if (docs.isEmpty()) {
            model.info("the user guide is docs/gui.md of the evojoint project (not found next to this application)");
            return;
        }
        if (documentOpener != null) {
            documentOpener.accept(docs.get().toUri().toString());
            model.info("the user guide: " + docs.get() + " (opened in the desktop's browser, if it has one)");
        } else {
            model.info("the user guide: " + docs.get());
        }
    }

    public Parent root() {
        return root;
    }

    public TabPane tabs() {
        return tabs;
    }

    public Stage stage() {
        return stage;
    }

    public MainViewModel model() {
        return model;
    }

    public Workspace workspace() {
        return model.workspace();
    }
}
