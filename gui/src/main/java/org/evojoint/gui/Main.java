package org.evojoint.gui;

import org.evojoint.gui.app.EvojointApp;

/**
 * The jar's entry point. A plain class rather than the {@code Application} subclass: launched from a fat jar
 * (JavaFX on the class path, not the module path), an {@code Application} main class is refused with "JavaFX
 * runtime components are missing", while a plain class that hands over to it starts normally.
 */
public final class Main {

    private Main() {
    }

    /** {@code evojoint gui [RUN_DIR | CONFIG.json | NET.json]}. */
    public static void main(String[] args) {
        EvojointApp.main(args);
    }
}
