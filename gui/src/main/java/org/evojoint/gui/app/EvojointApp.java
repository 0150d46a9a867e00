package org.evojoint.gui.app;

import javafx.application.Application;
import javafx.scene.Scene;
import javafx.stage.Stage;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.workspace.Workspace;

/** The desktop application: one main window over one {@link Workspace}. */
public final class EvojointApp extends Application {

    /** Launches the application (see {@link org.evojoint.gui.Main}). */
    public static void main(String[] args) {
        launch(EvojointApp.class, args);
    }

    @Override
    public void start(Stage stage) {
        Workspace workspace = new Workspace(FxThread.get(), Background.daemonPool());
        MainWindow window = new MainWindow(workspace, stage);
        stage.setTitle("evojoint");
        stage.setScene(new Scene(window.root(), 1280, 800));
        stage.show();
    }
}
