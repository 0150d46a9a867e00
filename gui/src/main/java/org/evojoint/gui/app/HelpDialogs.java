package org.evojoint.gui.app;

import java.io.IOException;
import java.io.InputStream;
import java.util.Properties;

import javafx.scene.control.Alert;
import javafx.scene.control.Label;
import javafx.scene.layout.GridPane;
import javafx.stage.Window;

/** Help, About and Help, Keyboard shortcuts. */
final class HelpDialogs {

    private HelpDialogs() {
    }

    /** The version Maven filtered into {@code version.properties} ("unknown" outside a build). */
    static String version() {
        Properties p = new Properties();
        try (InputStream in = HelpDialogs.class.getResourceAsStream("version.properties")) {
            if (in != null) {
                p.load(in);
            }
        } catch (IOException e) {
            return "unknown";
        }
        return p.getProperty("version", "unknown");
    }

    static void about(Window owner) {
        String docs = MainWindow.documentation().map(Object::toString).orElse("docs/gui.md in the evojoint project");
        Alert a = new Alert(Alert.AlertType.INFORMATION);
        a.initOwner(owner);
        a.setTitle("About evojoint");
        a.setHeaderText("evojoint " + version());
        a.setContentText("Evolves neural networks that learn anatomical joint constraints in quaternion space, after "
                + "the NetJEN system of Jenkins & Angel.\n\n"
                + "Java " + System.getProperty("java.version") + ", JavaFX " + System.getProperty("javafx.version")
                + "\n\nUser guide: " + docs
                + "\nThe command line: ./evojoint --help (docs/cli.md); net files: docs/net-format.md");
        a.getDialogPane().setMinWidth(560);
        a.showAndWait();
    }

    static void shortcuts(Window owner) {
        GridPane grid = new GridPane();
        grid.setId("shortcuts-table");
        grid.setHgap(24);
        grid.setVgap(4);
        int row = 0;
        for (Shortcut s : Shortcut.values()) {
            grid.addRow(row++, new Label(s.keys().getDisplayText()), new Label(s.action()));
        }
        grid.addRow(row, new Label(Shortcut.tab(1).getDisplayText() + " ... " + Shortcut.tab(9).getDisplayText()),
                new Label("View, the first to the ninth tab"));
        Alert a = new Alert(Alert.AlertType.INFORMATION);
        a.initOwner(owner);
        a.setTitle("Keyboard shortcuts");
        a.setHeaderText("Keyboard shortcuts");
        a.getDialogPane().setContent(grid);
        a.showAndWait();
    }
}
