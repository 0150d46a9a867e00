package org.evojoint.gui.app;

import java.nio.file.Path;
import java.util.Optional;

/**
 * The questions the window asks the user, behind one seam: {@link FxDialogs} asks them with JavaFX dialogs and
 * file choosers, tests answer them from a script. An empty answer means the user cancelled.
 */
public interface Dialogs {

    /** Save, discard or cancel, for the configuration called {@code document}. */
    UnsavedChoice unsavedChanges(String document);

    /** A file to write, starting from {@code suggested} (its directory and name). */
    Optional<Path> saveFile(String title, Path suggested);

    /** An existing file to read. */
    Optional<Path> openFile(String title);

    /** An existing directory to read. */
    Optional<Path> openDirectory(String title);

    /**
     * Whether to quit while a run writes {@code dir} (quitting stops it; its last completed generation stays on disk
     * for {@code evojoint resume}).
     */
    boolean quitWhileRunning(Path dir);

    /** The directory a new run writes to, starting from {@code suggested}; the user may edit it. */
    Optional<Path> runDirectory(Path suggested);
}
