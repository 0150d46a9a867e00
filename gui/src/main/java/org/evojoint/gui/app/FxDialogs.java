package org.evojoint.gui.app;

import java.io.File;
import java.nio.file.Path;
import java.util.Optional;

import javafx.scene.control.Alert;
import javafx.scene.control.ButtonBar;
import javafx.scene.control.ButtonType;
import javafx.scene.control.TextInputDialog;
import javafx.stage.DirectoryChooser;
import javafx.stage.FileChooser;
import javafx.stage.Window;

/** {@link Dialogs} asked with JavaFX alerts and the platform's file choosers, owned by the main window. */
final class FxDialogs implements Dialogs {

    private static final FileChooser.ExtensionFilter JSON = new FileChooser.ExtensionFilter("JSON files", "*.json");
    private static final FileChooser.ExtensionFilter ALL = new FileChooser.ExtensionFilter("All files", "*");

    private final Window owner;
    /** Where the last file or directory was chosen: the next chooser starts there. */
    private File lastDirectory = new File(System.getProperty("user.dir"));

    FxDialogs(Window owner) {
        this.owner = owner;
    }

    @Override
    public UnsavedChoice unsavedChanges(String document) {
        ButtonType save = new ButtonType("Save", ButtonBar.ButtonData.YES);
        ButtonType discard = new ButtonType("Discard", ButtonBar.ButtonData.NO);
        ButtonType cancel = new ButtonType("Cancel", ButtonBar.ButtonData.CANCEL_CLOSE);
        Alert a = new Alert(Alert.AlertType.CONFIRMATION, "", save, discard, cancel);
        a.initOwner(owner);
        a.setTitle("Unsaved changes");
        a.setHeaderText("The configuration \"" + document + "\" has unsaved changes.");
        a.setContentText("Save them first, discard them, or cancel?");
        ButtonType answer = a.showAndWait().orElse(cancel);
        return answer == save ? UnsavedChoice.SAVE : answer == discard ? UnsavedChoice.DISCARD : UnsavedChoice.CANCEL;
    }

    @Override
    public Optional<Path> saveFile(String title, Path suggested) {
        FileChooser c = chooser(title);
        Path abs = suggested.toAbsolutePath();
        if (abs.getParent() != null && abs.getParent().toFile().isDirectory()) {
            c.setInitialDirectory(abs.getParent().toFile());
        }
        c.setInitialFileName(abs.getFileName().toString());
        return remember(c.showSaveDialog(owner));
    }

    @Override
    public Optional<Path> openFile(String title) {
        return remember(chooser(title).showOpenDialog(owner));
    }

    @Override
    public Optional<Path> openDirectory(String title) {
        DirectoryChooser c = new DirectoryChooser();
        c.setTitle(title);
        c.setInitialDirectory(start());
        File dir = c.showDialog(owner);
        if (dir != null && dir.getParentFile() != null) {
            lastDirectory = dir.getParentFile();
        }
        return Optional.ofNullable(dir).map(File::toPath);
    }

    @Override
    public Optional<Path> runDirectory(Path suggested) {
        TextInputDialog d = new TextInputDialog(suggested.toString());
        d.initOwner(owner);
        d.setTitle("Start a run");
        d.setHeaderText("The run directory: a new or empty directory, which evojoint resume can continue later.");
        d.setContentText("Directory:");
        d.getEditor().setPrefColumnCount(48);
        return d.showAndWait().map(String::strip).filter(s -> !s.isEmpty()).map(Path::of);
    }

    @Override
    public boolean quitWhileRunning(Path dir) {
        ButtonType quit = new ButtonType("Stop and quit", ButtonBar.ButtonData.OK_DONE);
        Alert a = new Alert(Alert.AlertType.CONFIRMATION, "", quit, ButtonType.CANCEL);
        a.initOwner(owner);
        a.setTitle("A run is active");
        a.setHeaderText("An evolution is running in " + dir + ".");
        a.setContentText("Quitting stops it. The generations it completed stay in the directory, and"
                + " ./evojoint resume " + dir + " continues it.");
        return a.showAndWait().orElse(ButtonType.CANCEL) == quit;
    }

    private FileChooser chooser(String title) {
        FileChooser c = new FileChooser();
        c.setTitle(title);
        c.getExtensionFilters().addAll(JSON, ALL);
        c.setInitialDirectory(start());
        return c;
    }

    private File start() {
        return lastDirectory.isDirectory() ? lastDirectory : new File(System.getProperty("user.dir"));
    }

    private Optional<Path> remember(File f) {
        if (f != null && f.getParentFile() != null) {
            lastDirectory = f.getParentFile();
        }
        return Optional.ofNullable(f).map(File::toPath);
    }
}
