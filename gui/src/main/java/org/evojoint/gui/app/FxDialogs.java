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
        return path(c.showSaveDialog(owner));
    }

    @Override
    public Optional<Path> openFile(String title) {
        return path(chooser(title).showOpenDialog(owner));
    }

    @Override
    public Optional<Path> openDirectory(String title) {
        DirectoryChooser c = new DirectoryChooser();
        c.setTitle(title);
        c.setInitialDirectory(new File(System.getProperty("user.dir")));
        return path(c.showDialog(owner));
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

    private static FileChooser chooser(String title) {
        FileChooser c = new FileChooser();
        c.setTitle(title);
        c.getExtensionFilters().addAll(JSON, ALL);
        c.setInitialDirectory(new File(System.getProperty("user.dir")));
        return c;
    }

    private static Optional<Path> path(File f) {
        return Optional.ofNullable(f).map(File::toPath);
    }
}
