package org.evojoint.gui.run.view;

import java.io.File;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Objects;
import java.util.function.Consumer;

import javafx.beans.binding.Bindings;
import javafx.beans.property.ObjectProperty;
import javafx.geometry.Insets;
import javafx.geometry.Orientation;
import javafx.geometry.Pos;
import javafx.scene.Node;
import javafx.scene.control.Button;
import javafx.scene.control.CheckBox;
import javafx.scene.control.Label;
import javafx.scene.control.ProgressBar;
import javafx.scene.control.Separator;
import javafx.scene.control.Spinner;
import javafx.scene.control.SpinnerValueFactory;
import javafx.scene.control.SplitPane;
import javafx.scene.control.TextField;
import javafx.scene.control.Tooltip;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Priority;
import javafx.scene.layout.VBox;
import javafx.stage.DirectoryChooser;
import javafx.util.StringConverter;

import org.evojoint.gui.run.RunDirectories;
import org.evojoint.gui.run.RunState;
import org.evojoint.gui.run.RunViewModel;
import org.evojoint.gui.workspace.Workspace;

/**
 * The run view: a toolbar to start, pause, resume, stop and continue an evolution (with its thread count and run
 * directory) or open a run directory; the progress with the time left and the last error; the charts
 * ({@link RunCharts}) over the current generation's population ({@link PopulationTable}). It binds to the
 * workspace's {@link RunViewModel} and holds no run logic.
 */
public final class RunPane {

    /** Where new runs go by default, relative to the working directory (the CLI's examples use runs/ too). */
    static final Path DEFAULT_PARENT = Path.of("runs");

    private final Workspace workspace;
    private final RunViewModel vm;
    private Consumer<Path> runOpener;
    private final BorderPane root = new BorderPane();
    private final RunCharts charts;
    private final PopulationTable population;
    private final Label message = new Label();
    private final TextField directoryField = new TextField();
    private final ObjectProperty<Integer> threads; // kept: the spinner's bidirectional binding holds it weakly

    public RunPane(Workspace workspace) {
        this.workspace = workspace;
        this.vm = workspace.run();
        this.runOpener = vm::open;
        this.threads = workspace.threadsProperty().asObject();
        charts = new RunCharts(vm.getSeries(), vm.getTrainingCurve());
        population = new PopulationTable(workspace);
        root.getStylesheets().add(RunPane.class.getResource("run.css").toExternalForm());
        root.getStyleClass().add("run-pane");
        root.setTop(new VBox(4, toolbar(), progress(), message));
        SplitPane split = new SplitPane(charts.node(), table());
        split.setOrientation(Orientation.VERTICAL);
        split.setDividerPositions(0.62);
        root.setCenter(split);
        root.setPadding(new Insets(6));
        message.setId("run-message");
        message.getStyleClass().add("run-message");
        vm.errorProperty().addListener((o, was, now) -> message.setText(now));
        vm.stateProperty().addListener((o, was, now) -> runEnded(now));
        if (workspace.runDirectoryProperty().get() == null) {
            workspace.runDirectoryProperty().set(suggestion());
        }
    }

    /**
     * What "Open run..." does with the chosen directory: by default it shows the run here only; the window sets
     * File, Open run directory, which also loads the run's configuration, dataset and best net.
     */
    public void setRunOpener(Consumer<Path> opener) {
        runOpener = opener == null ? vm::open : opener;
    }

    public Node node() {
        return root;
    }

    RunCharts charts() {
        return charts;
    }

    PopulationTable population() {
        return population;
    }

    private Node toolbar() {
        Button start = button("start", "Start", "Start an evolution of the configuration in the run directory");
        Button pause = button("pause", "Pause", "Pause after the generation being evaluated");
        Button resume = button("resume", "Resume", "Resume the paused run");
        Button stop = button("stop", "Stop", "Stop now; the run directory resumes from its last generation");
        Button cont = button("continue", "Continue", "Continue the run shown from its last generation");
        Button open = button("open", "Open run\u2026", "Show a run directory made by evojoint evolve or here");
        start.disableProperty().bind(vm.canStartProperty().not().or(workspace.setup().validProperty().not()));
        pause.disableProperty().bind(vm.canPauseProperty().not());
        resume.disableProperty().bind(vm.canResumeProperty().not());
        stop.disableProperty().bind(vm.canStopProperty().not());
        cont.disableProperty().bind(vm.canContinueProperty().not());
        open.disableProperty().bind(vm.canStartProperty().not());
        start.setOnAction(e -> start());
        pause.setOnAction(e -> vm.pause());
        resume.setOnAction(e -> vm.resume());
        stop.setOnAction(e -> vm.stop());
        cont.setOnAction(e -> vm.continueRun(vm.directoryProperty().get(), workspace.threadsProperty().get()));
        open.setOnAction(e -> chooseDirectory("Open a run directory").ifPresent(d -> runOpener.accept(d)));

        Spinner<Integer> spinner = new Spinner<>();
        spinner.setId("threads");
        SpinnerValueFactory.IntegerSpinnerValueFactory counts = new SpinnerValueFactory.IntegerSpinnerValueFactory(1,
                Math.max(64, workspace.threadsProperty().get()), workspace.threadsProperty().get());
        counts.setConverter(new StringConverter<>() { // a typed non-number keeps the count instead of throwing
            @Override
            public String toString(Integer n) {
                return n == null ? "" : n.toString();
            }

            @Override
            public Integer fromString(String s) {
                try {
                    return Integer.valueOf(s.strip());
                } catch (NumberFormatException e) {
                    return counts.getValue();
                }
            }
        });
        spinner.setValueFactory(counts);
        spinner.getValueFactory().valueProperty().bindBidirectional(threads);
        spinner.setEditable(true);
        spinner.setPrefWidth(72);
        spinner.setTooltip(new Tooltip("Worker threads (results do not depend on them)"));

        directoryField.setId("run-directory");
        directoryField.setPrefColumnCount(24);
        HBox.setHgrow(directoryField, Priority.ALWAYS);
        workspace.runDirectoryProperty().addListener((o, was, now) -> showDirectory(now));
        showDirectory(workspace.runDirectoryProperty().get());
        directoryField.textProperty().addListener((o, was, now) -> directoryTyped(now));
        Button browse = button("browse", "Browse\u2026", "Choose the directory of the next run");
        browse.setOnAction(e -> chooseDirectory("Directory of the new run")
                .ifPresent(workspace.runDirectoryProperty()::set));

        HBox bar = new HBox(6, start, pause, resume, stop, cont, new Separator(Orientation.VERTICAL),
                new Label("threads"), spinner, new Label("run directory"), directoryField, browse,
                new Separator(Orientation.VERTICAL), open);
        bar.setAlignment(Pos.CENTER_LEFT);
        return bar;
    }

    private Node progress() {
        ProgressBar bar = new ProgressBar();
        bar.setId("run-progress");
        bar.progressProperty().bind(vm.progressProperty());
        bar.setPrefWidth(220);
        Label text = new Label();
        text.setId("run-progress-text");
        text.textProperty().bind(Bindings.createStringBinding(this::progressWords, vm.progressTextProperty(),
                vm.etaProperty(), vm.stateProperty(), vm.directoryProperty()));
        HBox row = new HBox(8, bar, text);
        row.setAlignment(Pos.CENTER_LEFT);
        return row;
    }

    /** "running: generation 3 of 5: 7 of 20 individuals trained, about 1 min 05 s left (runs/cone)". */
    private String progressWords() {
        RunState s = vm.getState();
        if (s == RunState.IDLE) {
            return "no run yet: start one, or open a run directory";
        }
        StringBuilder b = new StringBuilder(s.name().toLowerCase(Locale.ROOT));
        if (!vm.progressTextProperty().get().isEmpty()) {
            b.append(": ").append(vm.progressTextProperty().get());
        }
        if (!vm.etaProperty().get().isEmpty()) {
            b.append(", ").append(vm.etaProperty().get());
        }
        if (vm.directoryProperty().get() != null) {
            b.append(" (").append(vm.directoryProperty().get()).append(')');
        }
        return b.toString();
    }

    private Node table() {
        CheckBox follow = new CheckBox("select the fittest after each generation");
        follow.setId("follow-fittest");
        follow.selectedProperty().bindBidirectional(population.followFittestProperty());
        VBox box = new VBox(4, population.table(), follow);
        VBox.setVgrow(population.table(), Priority.ALWAYS);
        return box;
    }

    private static Button button(String id, String text, String tip) {
        Button b = new Button(text);
        b.setId(id);
        b.setTooltip(new Tooltip(tip));
        return b;
    }

    private void start() {
        message.setText("");
        if (workspace.setup().config().isEmpty()) {
            message.setText("the configuration is not valid: correct it in the setup first");
        } else if (workspace.runDirectoryProperty().get() == null) {
            message.setText("choose a run directory first");
        } else {
            workspace.startRun();
        }
    }

    /** A run started in the suggested directory fills it: the next run gets a fresh one. */
    private void runEnded(RunState s) {
        if (!s.isActive() && s != RunState.IDLE && s != RunState.FOLLOWING
                && workspace.runDirectoryProperty().get() != null
                && workspace.runDirectoryProperty().get().equals(vm.directoryProperty().get())) {
            workspace.runDirectoryProperty().set(suggestion());
        }
    }

    private Path suggestion() {
        Path current = workspace.runDirectoryProperty().get();
        Path parent = current != null && current.getParent() != null ? current.getParent() : DEFAULT_PARENT;
        return RunDirectories.suggest(parent, workspace.setup().nameProperty().get());
    }

    /** The field changes only when it names another directory, so that typing (a blank, say) is not undone. */
    private void showDirectory(Path p) {
        if (!Objects.equals(typed(directoryField.getText()), p)) {
            directoryField.setText(p == null ? "" : p.toString());
        }
    }

    private void directoryTyped(String text) {
        Path p;
        try {
            p = typed(text);
        } catch (InvalidPathException e) {
            message.setText("not a directory name: " + text.strip());
            return;
        }
        if (!Objects.equals(p, workspace.runDirectoryProperty().get())) {
            workspace.runDirectoryProperty().set(p);
        }
    }

    private static Path typed(String text) {
        try {
            return text == null || text.isBlank() ? null : Path.of(text.strip());
        } catch (InvalidPathException e) {
            return null;
        }
    }

    private java.util.Optional<Path> chooseDirectory(String title) {
        DirectoryChooser chooser = new DirectoryChooser();
        chooser.setTitle(title);
        Path current = workspace.runDirectoryProperty().get();
        File start = current == null ? null : current.toAbsolutePath().getParent().toFile();
        if (start != null && start.isDirectory()) {
            chooser.setInitialDirectory(start);
        }
        File f = chooser.showDialog(root.getScene() == null ? null : root.getScene().getWindow());
        return java.util.Optional.ofNullable(f).map(File::toPath);
    }
}
