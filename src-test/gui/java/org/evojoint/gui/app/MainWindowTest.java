package org.evojoint.gui.app;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowable;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import javafx.application.Platform;
import javafx.scene.Scene;
import javafx.scene.control.Label;
import javafx.scene.control.Menu;
import javafx.scene.control.MenuBar;
import javafx.scene.control.MenuItem;
import javafx.scene.control.RadioMenuItem;
import javafx.scene.input.KeyCombination;
import javafx.stage.Stage;
import javafx.stage.WindowEvent;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.run.RunState;
import org.evojoint.gui.workspace.Workspace;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/** The window headless (Monocle): its menus, the View menu over the tabs, the Run items' state, closing when dirty. */
@ExtendWith(ApplicationExtension.class)
class MainWindowTest {

    @TempDir
    static Path dir;

    /** Background work waits here until a test runs it, so a started run stays RUNNING. */
    private final List<Runnable> queued = new ArrayList<>();
    private final ScriptedDialogs dialogs = new ScriptedDialogs();
    private MainWindow window;
    private Stage stage;

    @Start
    void start(Stage stage) {
        this.stage = stage;
        Workspace ws = new Workspace(UiThread.sameThread(), (Background) queued::add);
        window = new MainWindow(AppFixtures.model(ws, dir, dialogs), dialogs, stage, null);
        stage.setScene(new Scene(window.root(), 1024, 700));
        stage.show();
    }

    private MenuBar bar(FxRobot robot) {
        return robot.lookup(".menu-bar").queryAs(MenuBar.class);
    }

    private Menu menu(FxRobot robot, String text) {
        return bar(robot).getMenus().stream().filter(m -> m.getText().equals(text)).findFirst().orElseThrow();
    }

    private MenuItem item(FxRobot robot, String menu, String id) {
        return menu(robot, menu).getItems().stream().filter(i -> id.equals(i.getId())).findFirst().orElseThrow();
    }

    @Test
    void theMenusHoldTheirItemsWithTheirShortcuts(FxRobot robot) {
        assertThat(bar(robot).getMenus()).extracting(Menu::getText).containsExactly("File", "Run", "View", "Help");
        assertThat(menu(robot, "File").getItems()).extracting(MenuItem::getText).containsExactly("New",
                "New from sample", "Open configuration...", "Save", "Save as...", null, "Open run directory...",
                "Open net...", "Open dataset...", "Export net...", null, "Recent files", null, "Quit");
        assertThat(menu(robot, "Run").getItems()).extracting(MenuItem::getText)
                .containsExactly("Start...", "Pause", "Resume", "Stop");
        assertThat(menu(robot, "Help").getItems()).extracting(MenuItem::getText)
                .containsExactly("About evojoint", "Keyboard shortcuts", "Documentation");
        assertThat(item(robot, "File", "save").getAccelerator()).isEqualTo(KeyCombination.keyCombination("Shortcut+S"));
        assertThat(item(robot, "File", "quit").getAccelerator()).isEqualTo(KeyCombination.keyCombination("Shortcut+Q"));
        assertThat(item(robot, "Run", "run-start").getAccelerator()).isEqualTo(KeyCombination.keyCombination("F5"));
        Menu samples = (Menu) item(robot, "File", "new-from-sample");
        assertThat(samples.getItems()).extracting(MenuItem::getText)
                .containsExactly("irregular-shoulder-3-layers", "irregular-shoulder", "regular-cone-20");
    }

    @Test
    void everyShortcutIsDistinct() {
        Set<KeyCombination> keys = new HashSet<>();
        for (Shortcut s : Shortcut.values()) {
            assertThat(keys.add(s.keys())).as(s.action()).isTrue();
        }
        assertThat(keys).doesNotContain(Shortcut.tab(1));
    }

    @Test
    void theViewMenuListsTheTabsAndSelectsThem(FxRobot robot) {
        assertThat(menu(robot, "View").getItems()).extracting(MenuItem::getText).containsExactly("No views");
        robot.interact(() -> {
            window.addView("Setup", "setup", new Label("setup"));
            window.addView("Run", "run", new Label("run"));
        });
        Menu view = menu(robot, "View");
        assertThat(view.getItems()).extracting(MenuItem::getId).containsExactly("view-setup", "view-run");
        assertThat(((RadioMenuItem) view.getItems().get(0)).isSelected()).isTrue();
        assertThat(view.getItems().get(1).getAccelerator()).isEqualTo(Shortcut.tab(2));

        robot.interact(() -> view.getItems().get(1).fire());
        assertThat(window.tabs().getSelectionModel().getSelectedItem().getId()).isEqualTo("run");
        robot.interact(() -> window.tabs().getSelectionModel().select(0));
        assertThat(((RadioMenuItem) view.getItems().get(0)).isSelected()).isTrue();
        assertThat(((RadioMenuItem) view.getItems().get(1)).isSelected()).isFalse();
    }

    @Test
    void aViewIdIsUniqueAndPlain(FxRobot robot) {
        robot.interact(() -> window.addView("Setup", "setup", new Label()));
        robot.interact(() -> {
            assertThat(catchThrowable(() -> window.addView("Again", "setup", new Label())))
                    .hasMessageContaining("already");
            assertThat(catchThrowable(() -> window.addView("Bad", "Bad Id", new Label())))
                    .hasMessageContaining("lower-case");
        });
    }

    @Test
    void theRunItemsFollowTheRunState(FxRobot robot) {
        MenuItem start = item(robot, "Run", "run-start"), pause = item(robot, "Run", "run-pause");
        MenuItem resume = item(robot, "Run", "run-resume"), stop = item(robot, "Run", "run-stop");
        Workspace ws = window.workspace();
        assertThat(List.of(start.isDisable(), pause.isDisable(), resume.isDisable(), stop.isDisable()))
                .containsExactly(false, true, true, true);

        robot.interact(() -> ws.setup().trainProperty().set(0));
        assertThat(start.isDisable()).isTrue(); // an invalid configuration cannot start

        robot.interact(() -> {
            ws.setup().trainProperty().set(50);
            dialogs.answer(dir.resolve("run-state"));
            start.fire();
        });
        assertThat(ws.run().getState()).isEqualTo(RunState.RUNNING);
        assertThat(List.of(start.isDisable(), pause.isDisable(), resume.isDisable(), stop.isDisable()))
                .containsExactly(true, false, true, false);

        robot.interact(stop::fire);
        assertThat(ws.run().getState()).isEqualTo(RunState.STOPPING);
        assertThat(pause.isDisable()).isTrue();
    }

    @Test
    void exportIsDisabledUntilANetIsShown(FxRobot robot) {
        MenuItem export = item(robot, "File", "export-net");
        assertThat(export.isDisable()).isTrue();
        robot.interact(() -> window.model().openNet(AppFixtures.samples().resolve("nets/regular-cone-20.net.json")));
        assertThat(export.isDisable()).isFalse();
    }

    @Test
    void theCloseButtonAsksWhenThereAreUnsavedChanges(FxRobot robot) {
        robot.interact(() -> window.workspace().setup().nameProperty().set("edited"));
        assertThat(stage.getTitle()).isEqualTo("edited — unsaved, new* - evojoint");

        dialogs.answer(UnsavedChoice.CANCEL);
        robot.interact(() -> stage.fireEvent(new WindowEvent(stage, WindowEvent.WINDOW_CLOSE_REQUEST)));
        assertThat(stage.isShowing()).isTrue();
        dialogs.answer(UnsavedChoice.CANCEL);
        robot.interact(() -> item(robot, "File", "quit").fire());
        assertThat(stage.isShowing()).isTrue();

        dialogs.answer(UnsavedChoice.DISCARD);
        robot.interact(() -> stage.fireEvent(new WindowEvent(stage, WindowEvent.WINDOW_CLOSE_REQUEST)));
        assertThat(stage.isShowing()).isFalse();
        assertThat(dialogs.asked).containsExactly("unsaved edited", "unsaved edited", "unsaved edited");
    }

    @Test
    void quittingDuringARunAsksAndStopsIt(FxRobot robot) {
        Workspace ws = window.workspace();
        robot.interact(() -> {
            dialogs.answer(dir.resolve("run-quit"));
            item(robot, "Run", "run-start").fire();
        });
        assertThat(ws.run().getState()).isEqualTo(RunState.RUNNING);

        dialogs.answerQuit(false);
        robot.interact(() -> item(robot, "File", "quit").fire());
        assertThat(stage.isShowing()).isTrue();
        assertThat(ws.run().getState()).isEqualTo(RunState.RUNNING);

        dialogs.answerQuit(true);
        robot.interact(() -> stage.fireEvent(new WindowEvent(stage, WindowEvent.WINDOW_CLOSE_REQUEST)));
        assertThat(stage.isShowing()).isFalse();
        assertThat(ws.run().getState()).isEqualTo(RunState.STOPPING);
        assertThat(dialogs.asked).containsExactly("run directory run-20261214-213005", "quit while running run-quit",
                "quit while running run-quit");
    }

    @Test
    void errorsReachTheStatusBarAsOneLine(FxRobot robot) {
        robot.interact(() -> window.model().open(dir.resolve("missing.json")));
        Label status = robot.lookup("#status").queryAs(Label.class);
        assertThat(status.getText()).isEqualTo(dir.resolve("missing.json") + ": does not exist");
        assertThat(status.getStyle()).contains("-fx-text-fill");
    }

    @Test
    void anUncaughtExceptionOnTheUiThreadBecomesTheStatusLine(FxRobot robot) {
        Thread.UncaughtExceptionHandler[] before = new Thread.UncaughtExceptionHandler[1];
        robot.interact(() -> {
            before[0] = Thread.currentThread().getUncaughtExceptionHandler();
            EvojointApp.reportUncaughtErrors(window);
        });
        try {
            Platform.runLater(() -> {
                throw new IllegalStateException("a view's bug\nsecond line");
            });
            WaitForAsyncUtils.waitForFxEvents();
            assertThat(window.model().statusProperty().get())
                    .isEqualTo("internal error: java.lang.IllegalStateException: a view's bug second line");
        } finally {
            robot.interact(() -> Thread.currentThread().setUncaughtExceptionHandler(before[0]));
        }
    }
}
