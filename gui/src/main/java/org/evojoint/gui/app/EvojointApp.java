package org.evojoint.gui.app;

import java.nio.file.Path;
import java.util.List;

import javafx.application.Application;
import javafx.geometry.Rectangle2D;
import javafx.scene.Scene;
import javafx.stage.Screen;
import javafx.stage.Stage;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.workspace.Workspace;

/**
 * The desktop application: one main window over one {@link Workspace}, opening the run directory, configuration or
 * net given on the command line, if any.
 */
public final class EvojointApp extends Application {

    /** Launches the application (see {@link org.evojoint.gui.Main}). */
    public static void main(String[] args) {
        launch(EvojointApp.class, args);
    }

    @Override
    public void start(Stage stage) {
        Workspace workspace = new Workspace(FxThread.get(), Background.daemonPool());
        MainWindow window = MainWindow.forApplication(workspace, stage, getHostServices()::showDocument);
        Views.install(window);
        reportUncaughtErrors(window);
        show(stage, window);
        List<String> args = getParameters().getRaw();
        if (!args.isEmpty()) {
            window.model().open(Path.of(args.get(0)));
        }
    }

    /**
     * Makes an exception that escapes an event handler on the calling (JavaFX application) thread a one-line message
     * in the window's status bar: a bug in a view must not end in a stack trace on the console.
     */
    static void reportUncaughtErrors(MainWindow window) {
        Thread.currentThread().setUncaughtExceptionHandler((t, e) -> window.model().report(e));
    }

    /** Shows the window at its default size, or the screen's when that is smaller. */
    static void show(Stage stage, MainWindow window) {
        Rectangle2D screen = Screen.getPrimary().getVisualBounds();
        stage.setScene(new Scene(window.root(), Math.min(MainWindow.WIDTH, screen.getWidth()),
                Math.min(MainWindow.HEIGHT, screen.getHeight())));
        stage.show();
    }
}
