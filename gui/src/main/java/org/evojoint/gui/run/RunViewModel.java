package org.evojoint.gui.run;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CancellationException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Supplier;

import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyBooleanWrapper;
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
 * pausing or stopping changes no result.
 */
public final class RunViewModel {

    private final UiThread ui;
    private final Background background;

    private final ReadOnlyObjectWrapper<RunState> state = new ReadOnlyObjectWrapper<>(this, "state", RunState.IDLE);
    private final ReadOnlyBooleanWrapper canStart = new ReadOnlyBooleanWrapper(this, "canStart", true);
    private final ReadOnlyBooleanWrapper canPause = new ReadOnlyBooleanWrapper(this, "canPause");
    private final ReadOnlyBooleanWrapper canResume = new ReadOnlyBooleanWrapper(this, "canResume");
    private final ReadOnlyBooleanWrapper canStop = new ReadOnlyBooleanWrapper(this, "canStop");
    private final ReadOnlyObjectWrapper<Path> directory = new ReadOnlyObjectWrapper<>(this, "directory");
    private final ReadOnlyIntegerWrapper generation = new ReadOnlyIntegerWrapper(this, "generation", -1);
    private final ReadOnlyIntegerWrapper generations = new ReadOnlyIntegerWrapper(this, "generations");
    private final ReadOnlyIntegerWrapper individualsDone = new ReadOnlyIntegerWrapper(this, "individualsDone");
    private final ReadOnlyIntegerWrapper individualsTotal = new ReadOnlyIntegerWrapper(this, "individualsTotal");
    private final ReadOnlyStringWrapper eta = new ReadOnlyStringWrapper(this, "eta", "");
    private final ReadOnlyStringWrapper error = new ReadOnlyStringWrapper(this, "error", "");
    private final ObservableList<GenerationPoint> series = FXCollections.observableArrayList();
    private final ObservableList<MemberRow> members = FXCollections.observableArrayList();
    private final ObservableList<EpochPoint> trainingCurve = FXCollections.observableArrayList();
    private final ObservableList<GenerationPoint> seriesView = FXCollections.unmodifiableObservableList(series);
    private final ObservableList<MemberRow> membersView = FXCollections.unmodifiableObservableList(members);
    private final ObservableList<EpochPoint> curveView = FXCollections.unmodifiableObservableList(trainingCurve);

    private RunControl control; // UI thread: that of the current run
    private int runId;          // UI thread: posts of an earlier run are ignored
    private double sessionSeconds;
    private int sessionGenerations;

    /** A model that posts to {@code ui} and runs evolutions on {@code background}. */
    public RunViewModel(UiThread ui, Background background) {
        if (ui == null || background == null) {
            throw new IllegalArgumentException("a run view model needs a UI thread and a background executor");
        }
        this.ui = ui;
        this.background = background;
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
     * {@link RunState#FAILED} with the CLI's message.
     *
     * @return false, changing nothing, when a run is active
     * @throws IllegalArgumentException when {@code threads < 1} or {@code dir} is null
     */
    public boolean continueRun(Path dir, int threads) {
        if (dir == null || threads < 1) {
            throw new IllegalArgumentException("continuing a run needs its directory and at least one thread");
        }
        if (!canStart.get()) {
            return false;
        }
        launch(dir, threads, () -> EvolutionRun.open(dir));
        return true;
    }

    private void launch(Path dir, int threads, Supplier<EvolutionRun> opener) {
        int id = ++runId;
        RunControl c = new RunControl();
        control = c;
        series.clear();
        members.clear();
        trainingCurve.clear();
        error.set("");
        eta.set("");
        generation.set(-1);
        generations.set(0);
        individualsDone.set(0);
        individualsTotal.set(0);
        sessionSeconds = 0;
        sessionGenerations = 0;
        directory.set(dir);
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
            listener.post(() -> {
                generations.set(total);
                individualsTotal.set(population);
                series.setAll(points);
                members.setAll(savedRows);
                if (saved != null) {
                    generation.set(saved.generation());
                }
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
        state.set(s);
    }

    /** The generation just completed: its chart point, its table, and the time left. */
    private void completed(Generation g, List<MemberRow> rows) {
        series.add(GenerationPoint.of(g.stats()));
        members.setAll(rows);
        sessionSeconds += g.stats().seconds();
        sessionGenerations++;
        int left = generations.get() - (g.number() + 1);
        eta.set(left <= 0 ? "" : etaText(left * sessionSeconds / sessionGenerations));
    }

    /** "about 1 h 02 min left", "about 3 min 05 s left", "about 12 s left": a time left, to the second. */
    static String etaText(double seconds) {
        long s = Math.max(0, Math.round(seconds));
        String t;
        if (s >= 3600) {
            t = String.format(Locale.ROOT, "%d h %02d min", s / 3600, s % 3600 / 60);
        } else if (s >= 60) {
            t = String.format(Locale.ROOT, "%d min %02d s", s / 60, s % 60);
        } else {
            t = s + " s";
        }
        return "about " + t + " left";
    }

    /**
     * The engine's calls, from its thread and the workers', turned into posts to the UI thread. Epochs are
     * buffered and posted in batches, at most one post pending at a time, so that fast trainings do not flood the
     * UI thread.
     */
    private final class Listener implements EvolutionListener {

        private final int id;
        private final Object curveLock = new Object();
        private final List<EpochPoint> pending = new ArrayList<>(); // guarded by curveLock
        private boolean restart;                                    // guarded by curveLock
        private int followedGeneration = -1;                        // guarded by curveLock
        private int followedIndex = -1;                             // guarded by curveLock
        private final AtomicBoolean drainPosted = new AtomicBoolean();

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
                }
                individualsTotal.set(total);
            });
        }

        /** The curve follows the individual whose training started last (epoch 0); the others' epochs are dropped. */
        @Override
        public void trainingEpoch(int g, int index, int epoch, double sse) {
            synchronized (curveLock) {
                if (epoch == 0) {
                    followedGeneration = g;
                    followedIndex = index;
                    pending.clear();
                    restart = true;
                }
                if (g != followedGeneration || index != followedIndex) {
                    return;
                }
                pending.add(new EpochPoint(epoch, sse));
            }
            if (!drainPosted.getAndSet(true)) {
                post(this::drainCurve);
            }
        }

        private void drainCurve() {
            drainPosted.set(false);
            List<EpochPoint> points;
            boolean fresh;
            synchronized (curveLock) {
                points = List.copyOf(pending);
                pending.clear();
                fresh = restart;
                restart = false;
            }
            if (fresh) {
                trainingCurve.setAll(points);
            } else {
                trainingCurve.addAll(points);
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
