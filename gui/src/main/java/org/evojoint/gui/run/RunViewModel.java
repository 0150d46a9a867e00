package org.evojoint.gui.run;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CancellationException;
import java.util.function.Supplier;

import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyBooleanWrapper;
import javafx.beans.property.ReadOnlyDoubleProperty;
import javafx.beans.property.ReadOnlyDoubleWrapper;
import javafx.beans.property.ReadOnlyIntegerProperty;
import javafx.beans.property.ReadOnlyIntegerWrapper;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.evolution.RunControl;
import org.evojoint.experiment.EvolutionResult;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.shown.ShownMember;
import org.evojoint.gui.shown.ShownNet;

/**
 * The run view's model: starts an evolution in a run directory on {@link Background}, lets it be paused,
 * resumed and stopped through a {@link RunControl}, and follows it in properties and lists a view binds to.
 *
 * <p>Every property and list changes only on the {@link UiThread} (the engine's calls are posted to it), and the
 * public methods are meant to be called there too. The state machine is {@link RunState}; a method called in a
 * state that does not allow it returns false and changes nothing, so a view may bind its buttons to the
 * {@code can*} properties and still call the methods safely.
 *
 * <p>A run started here is a normal run directory: {@code evojoint resume DIR} continues a stopped one, and
 * pausing or stopping changes no result. A run directory written elsewhere (a CLI {@code evolve}, another window)
 * is shown by {@link #open(Path)}, which follows it while it is incomplete ({@link RunState#FOLLOWING}).
 */
public final class RunViewModel {

    private final UiThread ui;
    private final Background background;

    private final ReadOnlyObjectWrapper<RunState> state = new ReadOnlyObjectWrapper<>(this, "state", RunState.IDLE);
    private final ReadOnlyBooleanWrapper canStart = new ReadOnlyBooleanWrapper(this, "canStart", true);
    private final ReadOnlyBooleanWrapper canPause = new ReadOnlyBooleanWrapper(this, "canPause");
    private final ReadOnlyBooleanWrapper canResume = new ReadOnlyBooleanWrapper(this, "canResume");
    private final ReadOnlyBooleanWrapper canStop = new ReadOnlyBooleanWrapper(this, "canStop");
    private final ReadOnlyBooleanWrapper canContinue = new ReadOnlyBooleanWrapper(this, "canContinue");
    private final ReadOnlyObjectWrapper<Path> directory = new ReadOnlyObjectWrapper<>(this, "directory");
    private final ReadOnlyIntegerWrapper generation = new ReadOnlyIntegerWrapper(this, "generation", -1);
    private final ReadOnlyIntegerWrapper generations = new ReadOnlyIntegerWrapper(this, "generations");
    private final ReadOnlyIntegerWrapper individualsDone = new ReadOnlyIntegerWrapper(this, "individualsDone");
    private final ReadOnlyIntegerWrapper individualsTotal = new ReadOnlyIntegerWrapper(this, "individualsTotal");
    private final ReadOnlyStringWrapper eta = new ReadOnlyStringWrapper(this, "eta", "");
    private final ReadOnlyStringWrapper error = new ReadOnlyStringWrapper(this, "error", "");
    private final ReadOnlyDoubleWrapper progress = new ReadOnlyDoubleWrapper(this, "progress");
    private final ReadOnlyStringWrapper progressText = new ReadOnlyStringWrapper(this, "progressText", "");
    private final ReadOnlyObjectWrapper<RunConfig> config = new ReadOnlyObjectWrapper<>(this, "config");
    private final ReadOnlyObjectWrapper<Generation> currentGeneration =
            new ReadOnlyObjectWrapper<>(this, "currentGeneration");
    private final ObservableList<GenerationPoint> series = FXCollections.observableArrayList();
    private final ObservableList<MemberRow> members = FXCollections.observableArrayList();
    private final ObservableList<EpochPoint> trainingCurve = FXCollections.observableArrayList();
    private final ObservableList<GenerationPoint> seriesView = FXCollections.unmodifiableObservableList(series);
    private final ObservableList<MemberRow> membersView = FXCollections.unmodifiableObservableList(members);
    private final ObservableList<EpochPoint> curveView = FXCollections.unmodifiableObservableList(trainingCurve);

    private final RunFollower follower;
    private RunControl control; // UI thread: that of the current run
    private int runId;          // UI thread: posts of an earlier run (or of an earlier opened directory) are ignored
    private double sessionSeconds;
    private int sessionGenerations;
    private boolean readFailed; // UI thread: the error shown is that of the last read of a followed directory

    /** A model that posts to {@code ui}, runs evolutions on {@code background} and follows with a daemon ticker. */
    public RunViewModel(UiThread ui, Background background) {
        this(ui, background, Ticker.daemon());
    }

    /** A model that reads a followed run directory again at each tick of {@code ticker}. */
    public RunViewModel(UiThread ui, Background background, Ticker ticker) {
        if (ui == null || background == null || ticker == null) {
            throw new IllegalArgumentException(
                    "a run view model needs a UI thread, a background executor and a ticker");
        }
        this.ui = ui;
        this.background = background;
        this.follower = new RunFollower(ui, background, ticker);
        generation.addListener(o -> updateProgress());
        individualsDone.addListener(o -> updateProgress());
        generations.addListener(o -> updateProgress());
        series.addListener((javafx.beans.Observable o) -> updateProgress());
        state.addListener(o -> updateProgress());
    }

    /**
     * Starts a new evolution of {@code config} in {@code dir} (which must be empty or not exist, as for
     * {@code evojoint evolve} without {@code --force}) with {@code threads} worker threads. Clears the series,
     * the table, the training curve and the error. A directory or configuration the run refuses ends in
     * {@link RunState#FAILED} with the CLI's message in {@link #errorProperty()}.
     *
     * @return false, changing nothing, when a run is active
     * @throws IllegalArgumentException when {@code threads < 1} or an argument is null
     */
    public boolean start(RunConfig config, Path dir, int threads) {
        if (config == null || dir == null || threads < 1) {
            throw new IllegalArgumentException("a run needs a configuration, a directory and at least one thread");
        }
        if (!canStart.get()) {
            return false;
        }
        launch(dir, threads, () -> EvolutionRun.create(config, dir, false));
        return true;
    }

    /**
     * Continues the run in {@code dir} (one stopped here or by the CLI, or interrupted) from its last
     * checkpoint, as {@code evojoint resume DIR} does: the series and the table first show the generations the
     * checkpoint holds. A directory that is not a run, or that another run is writing, ends in
     * {@link RunState#FAILED} with the CLI's message; but a directory being {@link #open followed} that another
     * process is writing keeps being followed, with that message in {@link #errorProperty()}, and false is
     * returned.
     *
     * @return false when a run is active (changing nothing) or a followed run is written elsewhere
     * @throws IllegalArgumentException when {@code threads < 1} or {@code dir} is null
     */
    public boolean continueRun(Path dir, int threads) {
        if (dir == null || threads < 1) {
            throw new IllegalArgumentException("continuing a run needs its directory and at least one thread");
        }
        if (!canStart.get()) {
            return false;
        }
        if (state.get() == RunState.FOLLOWING) {
            // taken here, so that a directory another process still writes keeps being followed, with the reason
            EvolutionRun run;
            try {
                run = EvolutionRun.open(dir);
            } catch (RuntimeException e) {
                error.set(ErrorMessages.of(e));
                readFailed = false;
                return false;
            }
            launch(dir, threads, () -> run);
            return true;
        }
        launch(dir, threads, () -> EvolutionRun.open(dir));
        return true;
    }

    /**
     * Shows the run directory {@code dir} (made by the CLI or by this application): its series, its last
     * generation's table, its generation count. A complete run ends in {@link RunState#COMPLETED}; an incomplete
     * one is followed ({@link RunState#FOLLOWING}): read again at every tick of the ticker, on the background,
     * its new generations appended, until it completes or another run is started or opened. A directory that is
     * not a run ends in {@link RunState#FAILED} with a one-line message. A followed run that no process writes
     * can be continued here ({@link #continueRun}).
     *
     * @return false, changing nothing, when a run is active
     * @throws IllegalArgumentException when {@code dir} is null
     */
    public boolean open(Path dir) {
        if (dir == null) {
            throw new IllegalArgumentException("opening a run needs its directory");
        }
        if (!canStart.get()) {
            return false;
        }
        ++runId; // posts of a run shown before are dropped
        clearShown(dir);
        setState(RunState.FOLLOWING);
        follower.follow(dir, this::show, this::readFailed);
        return true;
    }

    /** A first read that fails ends the view; a later one (a run restarted with --force, say) is shown and retried. */
    private void readFailed(boolean first, String message) {
        error.set(message);
        readFailed = true;
        if (first) {
            stopFollowing();
            setState(RunState.FAILED);
        }
    }

    /** Appends what is new in {@code snap} (or replaces all, when the run was started anew in the directory). */
    private void show(RunSnapshot snap) {
        if (readFailed) {
            error.set("");
            readFailed = false;
        }
        config.set(snap.config());
        generations.set(snap.config().evolution().generations());
        individualsTotal.set(snap.config().evolution().population());
        List<GenerationPoint> points = snap.points();
        int n = series.size();
        if (points.size() >= n && (n == 0 || points.get(n - 1).equals(series.get(n - 1)))) {
            if (points.size() > n) {
                series.addAll(points.subList(n, points.size()));
            }
        } else {
            series.setAll(points);
        }
        if (snap.last() == null) {
            currentGeneration.set(null);
            members.clear();
        } else if (currentGeneration.get() == null || currentGeneration.get().number() != snap.last().number()
                || !members.equals(snap.rows())) {
            currentGeneration.set(snap.last());
            members.setAll(snap.rows());
        }
        generation.set(snap.completedGenerations() - 1);
        individualsDone.set(snap.last() == null ? 0 : individualsTotal.get());
        int left = generations.get() - snap.completedGenerations();
        double perGeneration = snap.seconds().stream().mapToDouble(Double::doubleValue).average().orElse(0);
        eta.set(snap.complete() || left <= 0 || snap.seconds().isEmpty() ? "" : RunProgress.eta(left * perGeneration));
        if (snap.complete()) {
            stopFollowing();
            setState(RunState.COMPLETED);
        }
    }

    private void stopFollowing() {
        follower.stop();
    }

    /** Empties what is shown, for a run about to be shown in {@code dir}. */
    private void clearShown(Path dir) {
        stopFollowing();
        series.clear();
        members.clear();
        trainingCurve.clear();
        currentGeneration.set(null);
        config.set(null);
        error.set("");
        readFailed = false;
        eta.set("");
        generation.set(-1);
        generations.set(0);
        individualsDone.set(0);
        individualsTotal.set(0);
        directory.set(dir);
    }

    private void launch(Path dir, int threads, Supplier<EvolutionRun> opener) {
        int id = ++runId;
        RunControl c = new RunControl();
        control = c;
        clearShown(dir);
        sessionSeconds = 0;
        sessionGenerations = 0;
        setState(RunState.RUNNING);
        Listener listener = new Listener(id);
        background.execute(() -> evolve(id, opener, threads, c, listener));
    }

    /** Opens the run, shows what its checkpoint holds, runs it (on the background thread), posts how it ended. */
    private void evolve(int id, Supplier<EvolutionRun> opener, int threads, RunControl c, Listener listener) {
        RunState end;
        String message = "";
        try (EvolutionRun run = opener.get()) {
            int total = run.config().evolution().generations();
            int population = run.config().evolution().population();
            EvolutionState saved = run.checkpoint();
            List<GenerationPoint> points = new ArrayList<>();
            List<MemberRow> rows = List.of();
            if (saved != null) {
                saved.history().forEach(g -> points.add(GenerationPoint.of(g)));
                rows = MemberRow.of(saved.lastGeneration());
            }
            List<MemberRow> savedRows = rows;
            RunConfig runConfig = run.config();
            listener.post(() -> {
                config.set(runConfig);
                generations.set(total);
                individualsTotal.set(population);
                series.setAll(points);
                if (saved != null) { // first: a view showing the table's first row asks for its generation
                    currentGeneration.set(saved.lastGeneration());
                    generation.set(saved.generation());
                }
                members.setAll(savedRows);
            });
            EvolutionResult result = run.run(threads, listener, c);
            end = result.completed() ? RunState.COMPLETED : RunState.STOPPED;
        } catch (CancellationException e) { // stopped before its first generation completed
            end = RunState.STOPPED;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            end = RunState.STOPPED;
        } catch (RuntimeException | OutOfMemoryError e) {
            end = RunState.FAILED;
            message = ErrorMessages.of(e);
        }
        RunState finalState = end;
        String finalMessage = message;
        ui.execute(() -> {
            if (id == runId) {
                error.set(finalMessage);
                eta.set(""); // nothing is left to wait for
                setState(finalState);
            }
        });
    }

    /** Asks the run to pause after its current generation: RUNNING → PAUSING, then PAUSED. */
    public boolean pause() {
        if (!canPause.get()) {
            return false;
        }
        control.pause();
        setState(RunState.PAUSING);
        return true;
    }

    /** Lifts a pause, asked for or in effect: PAUSING or PAUSED → RUNNING. */
    public boolean resume() {
        if (!canResume.get()) {
            return false;
        }
        control.resume();
        setState(RunState.RUNNING);
        return true;
    }

    /**
     * Stops the run at once (the generation in progress is abandoned): → STOPPING, then STOPPED (or COMPLETED,
     * when the last generation completed first). The run directory resumes from its last checkpoint.
     */
    public boolean stop() {
        if (!canStop.get()) {
            return false;
        }
        control.stop();
        setState(RunState.STOPPING);
        return true;
    }

    /** The {@code can*} flags first: a listener of the state that calls back in sees the new rules. */
    private void setState(RunState s) {
        canStart.set(!s.isActive());
        canPause.set(s == RunState.RUNNING);
        canResume.set(s == RunState.PAUSING || s == RunState.PAUSED);
        canStop.set(s == RunState.RUNNING || s == RunState.PAUSING || s == RunState.PAUSED);
        canContinue.set((s == RunState.FOLLOWING || s == RunState.STOPPED) && directory.get() != null);
        state.set(s);
    }

    /** The generation just completed: its chart point, its table, and the time left. */
    private void completed(Generation g, List<MemberRow> rows) {
        series.add(GenerationPoint.of(g.stats()));
        currentGeneration.set(g);
        members.setAll(rows);
        sessionSeconds += g.stats().seconds();
        sessionGenerations++;
        refreshEta();
    }

    /** The time left, from this session's mean generation time; it shrinks as the generation in progress does. */
    private void refreshEta() {
        if (sessionGenerations == 0) {
            return; // nothing measured yet
        }
        double left = RunProgress.secondsLeft(generations.get(), series.size(), generation.get(),
                individualsDone.get(), individualsTotal.get(), sessionSeconds / sessionGenerations);
        eta.set(left <= 0 ? "" : RunProgress.eta(left));
    }

    private void updateProgress() {
        RunProgress p = RunProgress.of(state.get().isActive(), generation.get(), series.size(), generations.get(),
                individualsDone.get(), individualsTotal.get());
        progress.set(p.fraction());
        progressText.set(p.words());
    }

    /**
     * The engine's calls, from its thread and the workers', turned into posts to the UI thread; epochs go through
     * a {@link CurveBuffer}, in batches.
     */
    private final class Listener implements EvolutionListener {

        private final int id;
        private final CurveBuffer curve = new CurveBuffer();

        Listener(int id) {
            this.id = id;
        }

        void post(Runnable r) {
            ui.execute(() -> {
                if (id == runId) {
                    r.run();
                }
            });
        }

        @Override
        public void generationStarted(int g, int total) {
            post(() -> {
                generation.set(g);
                generations.set(total);
                individualsDone.set(0);
            });
        }

        @Override
        public void individualEvaluated(int g, int done, int total) {
            post(() -> { // posts from several workers may arrive out of order
                if (generation.get() == g && done > individualsDone.get()) {
                    individualsDone.set(done);
                    refreshEta();
                }
                individualsTotal.set(total);
            });
        }

        @Override
        public void trainingEpoch(int g, int index, int epoch, double sse) {
            if (curve.add(g, index, epoch, sse)) {
                post(this::drainCurve);
            }
        }

        private void drainCurve() {
            CurveBuffer.Batch b = curve.take();
            if (b.fresh()) {
                trainingCurve.setAll(b.points());
            } else {
                trainingCurve.addAll(b.points());
            }
        }

        @Override
        public void generationCompleted(Generation g, EvolutionState s) {
            List<MemberRow> rows = MemberRow.of(g); // sorted here, off the UI thread
            post(() -> completed(g, rows));
        }

        @Override
        public void paused(int g) {
            post(() -> {
                if (state.get() == RunState.PAUSING) {
                    setState(RunState.PAUSED);
                }
            });
        }
    }

    /**
     * The member that {@code row} (one of {@link #getMembers()}) shows, with its run's genome layout; empty when
     * the row is not of the current generation.
     */
    public Optional<ShownMember> shownMember(MemberRow row) {
        Generation g = currentGeneration.get();
        RunConfig c = config.get();
        if (row == null || g == null || c == null || !members.contains(row)) {
            return Optional.empty();
        }
        return Optional.of(MemberExport.member(c, g, row));
    }

    /**
     * The network of {@code row}'s member as a net file, built as the run builds {@code best-net.json} (its
     * provenance names the generation, the rank and the fitness); empty when the row is not of the current
     * generation.
     */
    public Optional<ShownNet> shownNet(MemberRow row) {
        Generation g = currentGeneration.get();
        RunConfig c = config.get();
        if (row == null || g == null || c == null || !members.contains(row)) {
            return Optional.empty();
        }
        return Optional.of(MemberExport.net(c, g, row));
    }

    public ReadOnlyObjectProperty<RunState> stateProperty() {
        return state.getReadOnlyProperty();
    }

    public RunState getState() {
        return state.get();
    }

    public ReadOnlyBooleanProperty canStartProperty() {
        return canStart.getReadOnlyProperty();
    }

    public ReadOnlyBooleanProperty canPauseProperty() {
        return canPause.getReadOnlyProperty();
    }

    public ReadOnlyBooleanProperty canResumeProperty() {
        return canResume.getReadOnlyProperty();
    }

    public ReadOnlyBooleanProperty canStopProperty() {
        return canStop.getReadOnlyProperty();
    }

    /** Whether {@link #continueRun} may continue {@link #directoryProperty()}: a run stopped here or a followed one. */
    public ReadOnlyBooleanProperty canContinueProperty() {
        return canContinue.getReadOnlyProperty();
    }

    /** The configuration of the run shown; null before a run starts or is read. */
    public ReadOnlyObjectProperty<RunConfig> configProperty() {
        return config.getReadOnlyProperty();
    }

    /** The last completed generation with its members' genomes and networks; null before the first. */
    public ReadOnlyObjectProperty<Generation> currentGenerationProperty() {
        return currentGeneration.getReadOnlyProperty();
    }

    /** The fraction of the run done, 0 to 1. */
    public ReadOnlyDoubleProperty progressProperty() {
        return progress.getReadOnlyProperty();
    }

    /** The progress in words ("generation 3 of 5: 7 of 20 individuals trained"); empty before a run. */
    public ReadOnlyStringProperty progressTextProperty() {
        return progressText.getReadOnlyProperty();
    }

    /** The directory of the current (or last) run; null before the first. */
    public ReadOnlyObjectProperty<Path> directoryProperty() {
        return directory.getReadOnlyProperty();
    }

    /** The generation being evaluated (0-based); -1 before the first starts. */
    public ReadOnlyIntegerProperty generationProperty() {
        return generation.getReadOnlyProperty();
    }

    /** The number of generations the run is configured for. */
    public ReadOnlyIntegerProperty generationsProperty() {
        return generations.getReadOnlyProperty();
    }

    /** How many individuals of the current generation are evaluated. */
    public ReadOnlyIntegerProperty individualsDoneProperty() {
        return individualsDone.getReadOnlyProperty();
    }

    /** The population size. */
    public ReadOnlyIntegerProperty individualsTotalProperty() {
        return individualsTotal.getReadOnlyProperty();
    }

    /** The estimated time left ("about 3 min 05 s left"), from this session's generations; empty when unknown. */
    public ReadOnlyStringProperty etaProperty() {
        return eta.getReadOnlyProperty();
    }

    /** Why the last run failed, in one line as the CLI says it; empty when it did not. */
    public ReadOnlyStringProperty errorProperty() {
        return error.getReadOnlyProperty();
    }

    /** One point per completed generation, in order (read-only). */
    public ObservableList<GenerationPoint> getSeries() {
        return seriesView;
    }

    /** The last completed generation's members, fittest first (read-only). */
    public ObservableList<MemberRow> getMembers() {
        return membersView;
    }

    /** The training curve of the individual being trained (read-only). */
    public ObservableList<EpochPoint> getTrainingCurve() {
        return curveView;
    }
}
