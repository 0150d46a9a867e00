package org.evojoint.gui.app;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Clock;
import java.util.List;
import java.util.Optional;

import javafx.beans.Observable;
import javafx.beans.binding.BooleanBinding;
import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;

import org.evojoint.config.RunConfig;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.gui.setup.SetupViewModel;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.gui.workspace.Workspace;
import org.evojoint.netfile.NetFile;

/**
 * The window's document logic, without the toolkit: which configuration file is open and whether it has unsaved
 * changes (the title), opening each kind of file into the {@link Workspace}, saving, exporting the shown net,
 * recent files, starting a run, and the status line. Questions to the user go through {@link Dialogs}; every
 * failure becomes one line in {@link #statusProperty()}. Call it on the UI thread.
 */
public final class MainViewModel {


    private static final String NO_NET =
            "there is no net to export: open a net or a run directory, or select an individual of a run";

    private final Workspace workspace;
    private final SetupViewModel setup;
    private final Dialogs dialogs;
    private final RecentFiles recentStore;
    private final Path workingDirectory;
    private final DatasetUpdater datasets;
    private final StatusLine status = new StatusLine();
    private final RunActions runs;

    private final ReadOnlyObjectWrapper<Path> currentFile = new ReadOnlyObjectWrapper<>(this, "currentFile");
    /** Where an unsaved configuration came from ("new", "sample regular-cone-20.json", "run runs/x"). */
    private final ReadOnlyStringWrapper origin = new ReadOnlyStringWrapper(this, "origin", "new");
    private final ReadOnlyStringWrapper title = new ReadOnlyStringWrapper(this, "title");
    private final ObservableList<Path> recent = FXCollections.observableArrayList();
    private final ObservableList<Path> recentView = FXCollections.unmodifiableObservableList(recent);
    private final BooleanBinding canExport;
    private boolean loading; // true while a file replaces the setup: its property changes are not edits

    /**
     * @param dialogs          how the user is asked (save, discard or cancel; where to save)
     * @param recent           where recent files are kept
     * @param workingDirectory the directory new runs go under ({@code runs/}) and files are suggested in
     * @param clock            stamps the default run directory
     * @param debounceMillis   how long the configuration must stay unchanged before its dataset is regenerated
     */
    public MainViewModel(Workspace workspace, Dialogs dialogs, RecentFiles recent, Path workingDirectory, Clock clock,
                         long debounceMillis) {
        this.workspace = workspace;
        this.setup = workspace.setup();
        this.dialogs = dialogs;
        this.recentStore = recent;
        this.workingDirectory = workingDirectory.toAbsolutePath();
        this.datasets = new DatasetUpdater(workspace, debounceMillis, status::fail);
        this.runs = new RunActions(workspace, dialogs, status, this.workingDirectory, clock, this::baseName);
        this.recent.setAll(recent.list());
        canExport = workspace.netProperty().isNotNull();
        for (Observable o : new Observable[] {setup.nameProperty(), setup.dirtyProperty(), currentFile, origin}) {
            o.addListener(x -> updateTitle());
        }
        updateTitle();
        for (Observable o : datasetKeys(setup)) {
            o.addListener(x -> {
                if (!loading) {
                    setup.config().ifPresent(datasets::configChanged);
                }
            });
        }
    }

    /** The application's model: recent files in {@link RecentFiles#defaultStore()}, runs under the working dir. */
    public static MainViewModel forApplication(Workspace workspace, Dialogs dialogs) {
        return new MainViewModel(workspace, dialogs, new RecentFiles(RecentFiles.defaultStore()), Path.of(""),
                Clock.systemDefaultZone(), 400);
    }

    /** The keys a dataset is made from: an edit of one of them regenerates it. */
    private static Observable[] datasetKeys(SetupViewModel s) {
        return new Observable[] {s.limbAxisProperty(), s.shapeProperty(), s.coneCenterProperty(),
                s.coneRadiusDegProperty(), s.polygonCenterProperty(), s.vertices(), s.dataset().samplerKindProperty(),
                s.dataset().twistMinDegProperty(), s.dataset().twistMaxDegProperty(),
                s.trainProperty(), s.validationProperty(), s.testProperty(), s.hemisphereProperty(), s.targetProperty(),
                s.inputModeProperty(), s.invalidShareProperty(), s.dataset().boundaryShareProperty(),
                s.dataset().boundaryBandDegProperty(), s.datasetSeedProperty()};
    }

    // ---- opening

    /** Opens {@code path} as what its content is: a run directory, a configuration or a net file. */
    public boolean open(Path path) {
        FileKind kind;
        try {
            kind = FileKind.of(path);
        } catch (RuntimeException e) {
            return fail(ErrorMessages.of(e));
        }
        return switch (kind) {
            case RUN_DIRECTORY -> openRunDirectory(path);
            case CONFIGURATION -> openConfiguration(path);
            case NET -> openNet(path);
        };
    }

    /** Replaces the edited configuration by {@code file} (asking first when there are unsaved changes). */
    public boolean openConfiguration(Path file) {
        if (!mayDiscardChanges() || !load(file)) {
            return false;
        }
        currentFile.set(file);
        remember(file);
        return info("opened " + file);
    }

    /** Starts a new configuration from {@link SetupViewModel#DEFAULT}, not saved anywhere yet. */
    public boolean newConfiguration() {
        if (!mayDiscardChanges()) {
            return false;
        }
        loading = true;
        try {
            setup.newDefault();
        } finally {
            loading = false;
        }
        becomeCopy("new");
        datasets.configOpened(SetupViewModel.DEFAULT);
        return info("new configuration");
    }

    /** Starts a new configuration as a copy of {@code sample}, which stays untouched (Save asks where). */
    public boolean newFromSample(Path sample) {
        if (!mayDiscardChanges() || !load(sample)) {
            return false;
        }
        becomeCopy("sample " + sample.getFileName());
        return info("new configuration from the sample " + sample.getFileName());
    }

    /**
     * Shows a run directory (the CLI's or the window's): its configuration as an unsaved copy (saving never writes
     * into the run directory), its dataset and its best net when it has them.
     */
    public boolean openRunDirectory(Path dir) {
        if (!Files.isRegularFile(dir.resolve(EvolutionRun.CONFIG))) {
            return fail(dir + ": is not a run directory (it has no " + EvolutionRun.CONFIG + ")");
        }
        if (!mayDiscardChanges()) {
            return false;
        }
        Path config = dir.resolve(EvolutionRun.CONFIG);
        loading = true;
        boolean loaded;
        try {
            loaded = setup.load(config);
        } finally {
            loading = false;
        }
        if (!loaded) {
            return fail(naming(config, setup.fileErrorProperty().get()));
        }
        becomeCopy("run " + dir);
        workspace.run().open(dir); // its generations in the run view, followed while another process writes it
        Path csv = dir.resolve(EvolutionRun.DATASET);
        if (Files.isRegularFile(csv)) {
            datasets.runOpened(setup.config().orElseThrow(), csv);
        } else {
            datasets.configOpened(setup.config().orElseThrow()); // a run that has not written its dataset yet
        }
        Path best = dir.resolve(EvolutionRun.BEST_NET);
        if (Files.isRegularFile(best)) {
            try {
                workspace.netProperty().set(new ShownNet(NetFile.read(best), "best net of " + dir.getFileName(), best));
            } catch (RuntimeException e) {
                remember(dir);
                return fail(ErrorMessages.of(e));
            }
        }
        remember(dir);
        return info("opened the run directory " + dir);
    }

    /** Shows the net in {@code file} (the 3D view, tracks and Export use it), with a dataset of its joint. */
    public boolean openNet(Path file) {
        NetFile net;
        try {
            net = NetFile.read(file);
        } catch (RuntimeException e) {
            return fail(ErrorMessages.of(e));
        }
        String label = file.getFileName().toString();
        workspace.netProperty().set(new ShownNet(net, label, file));
        datasets.netOpened(net, label);
        remember(file);
        return info("opened the net " + file);
    }

    /**
     * Shows the patterns of a dataset file (as {@code evojoint dataset} writes it), for the shown net's joint, or
     * the edited configuration's when no net is shown: the 3D view then evaluates the net on them, as
     * {@code evojoint eval NET --data FILE} does. A dataset file holds patterns, not the joint they were made for.
     */
    public boolean openDataset(Path csv) {
        ShownNet net = workspace.netProperty().get();
        if (net != null) {
            datasets.fileOpened(csv, net.net().limbAxis(), net.net().constraint());
        } else {
            RunConfig config = setup.config().orElse(null);
            if (config == null) {
                return fail(csv + ": open a net or a valid configuration first: a dataset file holds the patterns,"
                        + " not the joint they are for");
            }
            datasets.fileOpened(csv, config.limbAxis(), config.constraint());
        }
        return info("reading the dataset " + csv + (net != null ? " for the joint of " + net.label() : ""));
    }

    private boolean load(Path file) {
        loading = true;
        boolean ok;
        try {
            ok = setup.load(file);
        } finally {
            loading = false;
        }
        if (!ok) {
            return fail(naming(file, setup.fileErrorProperty().get()));
        }
        datasets.configOpened(setup.config().orElseThrow());
        return true;
    }

    /** {@code message}, prefixed by the file when it does not name it (a wrong key names only the key). */
    private static String naming(Path file, String message) {
        return message.contains(file.toString()) ? message : file + ": " + message;
    }

    private void becomeCopy(String from) {
        currentFile.set(null);
        origin.set(from);
    }

    // ---- saving

    /** Saves to the open file, or asks where when there is none. */
    public boolean save() {
        Path file = currentFile.get();
        if (file == null) {
            return saveAs();
        }
        return saveTo(file);
    }

    /** Asks where, then saves there. */
    public boolean saveAs() {
        Optional<Path> file = dialogs.saveFile("Save configuration", suggestedConfigFile());
        return file.isPresent() && saveTo(file.get());
    }

    /** Saves to {@code file} (as the CLI writes configurations), which becomes the open file. */
    public boolean saveTo(Path file) {
        if (!setup.save(file)) {
            return fail(setup.fileErrorProperty().get());
        }
        currentFile.set(file);
        remember(file);
        return info("saved " + file);
    }

    /**
     * Whether the edited configuration may be replaced or the window closed: true when nothing is unsaved, or the
     * user saved (successfully) or discarded the changes; false when they cancelled or the save failed.
     */
    public boolean mayDiscardChanges() {
        if (!setup.dirtyProperty().get()) {
            return true;
        }
        return switch (dialogs.unsavedChanges(documentName())) {
            case SAVE -> save();
            case DISCARD -> true;
            case CANCEL -> false;
        };
    }

    /**
     * Whether the window may close: unsaved changes saved or discarded ({@link #mayDiscardChanges()}), and an active
     * run, if any, confirmed to be stopped (which is asked for here; its checkpoint stays resumable).
     */
    public boolean mayQuit() {
        return mayDiscardChanges() && runs.mayQuit();
    }

    /** Writes the shown net to {@code file} atomically, as {@code evojoint evolve} writes best-net.json. */
    public boolean exportNet(Path file) {
        ShownNet net = workspace.netProperty().get();
        if (net == null) {
            return fail(NO_NET);
        }
        try {
            net.net().write(file);
        } catch (RuntimeException e) {
            return fail(ErrorMessages.of(e));
        }
        return info("exported " + net.label() + " to " + file);
    }

    /** Asks where, then exports the shown net there. */
    public boolean exportNet() {
        if (workspace.netProperty().get() == null) {
            return fail(NO_NET);
        }
        Optional<Path> file = dialogs.saveFile("Export net", workingDirectory.resolve(baseName() + ".net.json"));
        return file.isPresent() && exportNet(file.get());
    }

    // ---- running

    /** {@code runs/<configuration name>-<yyyyMMdd-HHmmss>} under the working directory. */
    public Path defaultRunDirectory() {
        return runs.defaultRunDirectory();
    }

    /** Asks for the run directory (offering {@link #defaultRunDirectory()}), then starts the evolution there. */
    public boolean startRun() {
        return runs.startRun();
    }

    /** Starts an evolution of the edited configuration in {@code dir} (a new or empty directory). */
    public boolean startRun(Path dir) {
        return runs.startRun(dir);
    }

    // ---- status

    /** Shows {@code message} as the status line (not an error); returns true, for the actions' results. */
    public boolean info(String message) {
        return status.info(message);
    }

    /** Shows a one-line error as the status line; returns false, for the actions' results. */
    public boolean fail(String message) {
        return status.fail(message);
    }

    /** Shows {@code t} as one line (uncaught exceptions of the UI thread end here). */
    public void report(Throwable t) {
        fail(ErrorMessages.of(t));
    }

    private void remember(Path path) {
        try {
            recent.setAll(recentStore.add(path));
        } catch (RuntimeException e) {
            recent.setAll(recentStore.list());
        }
    }

    /** The recent files list again, with entries that disappeared removed. */
    public void refreshRecent() {
        recent.setAll(recentStore.list());
    }

    private String baseName() {
        String name = setup.nameProperty().get();
        return name == null || name.isBlank() ? "run" : name.strip().replaceAll("[^A-Za-z0-9._-]+", "-");
    }

    private Path suggestedConfigFile() {
        Path file = currentFile.get();
        return file != null ? file : workingDirectory.resolve(baseName() + ".json");
    }

    /** The configuration's name for titles and questions ("untitled" when blank). */
    public String documentName() {
        String name = setup.nameProperty().get();
        return name == null || name.isBlank() ? "untitled" : name;
    }

    private void updateTitle() {
        Path file = currentFile.get();
        String where = file != null ? file.getFileName().toString() : "unsaved, " + origin.get();
        title.set(documentName() + " — " + where + (setup.dirtyProperty().get() ? "*" : ""));
    }

    // ---- properties

    public Workspace workspace() {
        return workspace;
    }

    /** The configuration file being edited; null for a new or copied configuration not saved yet. */
    public ReadOnlyObjectProperty<Path> currentFileProperty() {
        return currentFile.getReadOnlyProperty();
    }

    /** "name — file*": the star while there are unsaved changes. */
    public ReadOnlyStringProperty titleProperty() {
        return title.getReadOnlyProperty();
    }

    /** The last message or error, one line. */
    public ReadOnlyStringProperty statusProperty() {
        return status.textProperty();
    }

    public ReadOnlyBooleanProperty statusIsErrorProperty() {
        return status.errorProperty();
    }

    /** Recently opened files and run directories that still exist, most recent first. */
    public ObservableList<Path> recentFiles() {
        return recentView;
    }

    /** Run, Start is possible: the configuration is valid and no run is active. */
    public BooleanBinding canStartProperty() {
        return runs.canStartProperty();
    }

    /** File, Export net is possible: a net is shown. */
    public BooleanBinding canExportProperty() {
        return canExport;
    }

    /** The sample configurations of File, New from sample. */
    public List<Path> samples() {
        return Samples.find();
    }
}
