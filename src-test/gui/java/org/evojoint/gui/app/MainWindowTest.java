package org.evojoint.gui.app;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.scene.Scene;
import javafx.scene.control.MenuBar;
import javafx.stage.Stage;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.workspace.Workspace;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

/** The window opens headless (Monocle) with its menu bar. */
@ExtendWith(ApplicationExtension.class)
class MainWindowTest {

    private MainWindow window;

    @Start
    void start(Stage stage) {
        window = new MainWindow(new Workspace(UiThread.sameThread(), Background.inline()), stage);
        stage.setScene(new Scene(window.root(), 1024, 700));
        stage.show();
    }

    @Test
    void theMenuBarHasTheFourMenus(FxRobot robot) {
        MenuBar bar = robot.lookup(".menu-bar").queryAs(MenuBar.class);
        assertThat(bar.getMenus()).extracting(m -> m.getText()).containsExactly("File", "Run", "View", "Help");
    }
}
