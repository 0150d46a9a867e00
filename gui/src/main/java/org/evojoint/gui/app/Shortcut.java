package org.evojoint.gui.app;

import javafx.scene.input.KeyCombination;

/** The window's keyboard shortcuts: one place for the menus' accelerators and Help, Keyboard shortcuts. */
public enum Shortcut {
    NEW("File, New", "Shortcut+N"),
    OPEN_CONFIGURATION("File, Open configuration...", "Shortcut+O"),
    OPEN_RUN("File, Open run directory...", "Shortcut+R"),
    OPEN_NET("File, Open net...", "Shortcut+Shift+O"),
    SAVE("File, Save", "Shortcut+S"),
    SAVE_AS("File, Save as...", "Shortcut+Shift+S"),
    EXPORT_NET("File, Export net...", "Shortcut+E"),
    QUIT("File, Quit", "Shortcut+Q"),
    START("Run, Start...", "F5"),
    PAUSE("Run, Pause", "F6"),
    RESUME("Run, Resume", "F7"),
    STOP("Run, Stop", "F8"),
    SHORTCUTS("Help, Keyboard shortcuts", "F1");

    private final String action;
    private final KeyCombination keys;

    Shortcut(String action, String keys) {
        this.action = action;
        this.keys = KeyCombination.keyCombination(keys);
    }

    /** The menu item, as "Menu, Item". */
    public String action() {
        return action;
    }

    public KeyCombination keys() {
        return keys;
    }

    /** View, the n-th tab (1 to 9): Ctrl+n. */
    public static KeyCombination tab(int n) {
        return KeyCombination.keyCombination("Shortcut+" + n);
    }
}
