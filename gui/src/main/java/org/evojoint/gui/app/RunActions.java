package org.evojoint.gui.app;

import java.nio.file.Path;
import java.time.Clock;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.Optional;
import java.util.TreeMap;
import java.util.function.Supplier;

import javafx.beans.binding.Bindings;
import javafx.beans.binding.BooleanBinding;

import org.evojoint.gui.run.RunState;
import org.evojoint.gui.run.RunViewModel;
import org.evojoint.gui.setup.SetupViewModel;
import org.evojoint.gui.workspace.Workspace;

/**
 * Run, Start and the run's part of quitting, for {@link MainViewModel}: the default run directory, starting from a
 * valid configuration only, stopping an active run before the window closes, and the run's outcome in the status
 * line.
 */
final class RunActions {

    private static final DateTimeFormatter RUN_STAMP = DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss");

    private final Workspace workspace;
    private final SetupViewModel setup;
    private final RunViewModel run;
    private final Dialogs dialogs;
    private final StatusLine status;
    private final Path workingDirectory;
    private final Clock clock;
    private final Supplier<String> baseName;
    private final BooleanBinding canStart;

    RunActions(Workspace workspace, Dialogs dialogs, StatusLine status, Path workingDirectory, Clock clock,
               Supplier<String> baseName) {
        this.workspace = workspace;
        this.setup = workspace.setup();
        this.run = workspace.run();
        this.dialogs = dialogs;
        this.status = status;
        this.workingDirectory = workingDirectory;
        this.clock = clock;
        this.baseName = baseName;
        canStart = Bindings.createBooleanBinding(() -> setup.validProperty().get() && run.canStartProperty().get(),
                setup.validProperty(), run.canStartProperty());
        run.stateProperty().addListener((o, was, now) -> reportState(now));
        run.errorProperty().addListener((o, was, now) -> {
            if (now != null && !now.isEmpty()) {
                status.fail("run: " + now);
            }
        });
    }

    private void reportState(RunState now) {
        Path dir = run.directoryProperty().get();
        if (now == RunState.COMPLETED) {
            status.info("the run in " + dir + " completed");
        } else if (now == RunState.STOPPED) {
            status.info("the run in " + dir + " stopped at its last checkpoint; evojoint resume " + dir
                    + " continues it");
        } else if (now == RunState.PAUSED) {
            status.info("the run in " + dir + " is paused after generation " + run.generationProperty().get());
        }
    }

    BooleanBinding canStartProperty() {
        return canStart;
    }

    Path defaultRunDirectory() {
        String stamp = LocalDateTime.now(clock).format(RUN_STAMP);
        return workingDirectory.resolve("runs").resolve(baseName.get() + "-" + stamp);
    }

    boolean startRun() {
        if (!setup.validProperty().get()) {
            return status.fail(invalid());
        }
        Optional<Path> dir = dialogs.runDirectory(defaultRunDirectory());
        return dir.isPresent() && startRun(dir.get());
    }

    boolean startRun(Path dir) {
        workspace.runDirectoryProperty().set(dir);
        if (!workspace.startRun()) {
            return status.fail(setup.validProperty().get() ? "a run is already active: stop it first" : invalid());
        }
        RunState now = run.getState();
        if (now == RunState.FAILED) {
            return false; // its message is in the status line already
        }
        return now.isActive() ? status.info("started a run in " + dir) : true;
    }

    /** Whether the window may close as far as the run is concerned; an active run is stopped once confirmed. */
    boolean mayQuit() {
        if (!run.getState().isActive()) {
            return true;
        }
        if (!dialogs.quitWhileRunning(run.directoryProperty().get())) {
            return false;
        }
        run.stop();
        return true;
    }

    private String invalid() {
        return "the configuration is not valid: " + String.join("; ", new TreeMap<>(setup.errors()).values());
    }
}
