package org.evojoint.gui.app;

import java.nio.file.Path;
import java.util.List;

import javafx.collections.ListChangeListener;
import javafx.scene.control.Menu;
import javafx.scene.control.MenuBar;
import javafx.scene.control.MenuItem;
import javafx.scene.control.RadioMenuItem;
import javafx.scene.control.SeparatorMenuItem;
import javafx.scene.control.Tab;
import javafx.scene.control.TabPane;
import javafx.scene.control.ToggleGroup;

import org.evojoint.gui.run.RunViewModel;

/** The main window's menu bar: File, Run, View (one item per tab) and Help, each item wired to the window's model. */
final class MainMenus {

    private final MainWindow window;
    private final MainViewModel model;
    private final Dialogs dialogs;

    MainMenus(MainWindow window, MainViewModel model, Dialogs dialogs) {
        this.window = window;
        this.model = model;
        this.dialogs = dialogs;
    }

    MenuBar build() {
        return new MenuBar(file(), run(), view(window.tabs()), help());
    }

    private Menu file() {
        Menu samples = new Menu("New from sample");
        samples.setId("new-from-sample");
        fillSamples(samples);
        samples.setOnShowing(e -> fillSamples(samples));
        Menu recent = new Menu("Recent files");
        recent.setId("recent-files");
        fillRecent(recent);
        model.recentFiles().addListener((ListChangeListener<Path>) c -> fillRecent(recent));
        recent.setOnShowing(e -> model.refreshRecent());
        MenuItem export = item("export-net", "Export net...", Shortcut.EXPORT_NET, model::exportNet);
        export.disableProperty().bind(model.canExportProperty().not());
        Menu file = new Menu("File", null,
                item("new", "New", Shortcut.NEW, model::newConfiguration),
                samples,
                item("open-configuration", "Open configuration...", Shortcut.OPEN_CONFIGURATION,
                        () -> dialogs.openFile("Open configuration").ifPresent(model::openConfiguration)),
                item("save", "Save", Shortcut.SAVE, model::save),
                item("save-as", "Save as...", Shortcut.SAVE_AS, model::saveAs),
                new SeparatorMenuItem(),
                item("open-run", "Open run directory...", Shortcut.OPEN_RUN,
                        () -> dialogs.openDirectory("Open run directory").ifPresent(model::openRunDirectory)),
                item("open-net", "Open net...", Shortcut.OPEN_NET,
                        () -> dialogs.openFile("Open net").ifPresent(model::openNet)),
                item("open-dataset", "Open dataset...", null,
                        () -> dialogs.openFile("Open dataset").ifPresent(model::openDataset)),
                export,
                new SeparatorMenuItem(),
                recent,
                new SeparatorMenuItem(),
                item("quit", "Quit", Shortcut.QUIT, window::quit));
        file.setId("file-menu");
        return file;
    }

    private void fillSamples(Menu menu) {
        List<Path> found;
        try {
            found = model.samples();
        } catch (RuntimeException e) {
            model.report(e);
            found = List.of();
        }
        menu.getItems().setAll(found.stream().map(p -> item("sample-" + stem(p), stem(p), null,
                () -> model.newFromSample(p))).toList());
        if (found.isEmpty()) {
            MenuItem none = new MenuItem("No samples found");
            none.setDisable(true);
            menu.getItems().add(none);
        }
    }

    private void fillRecent(Menu menu) {
        menu.getItems().setAll(model.recentFiles().stream()
                .map(p -> item(null, p.toString(), null, () -> model.open(p))).toList());
        if (menu.getItems().isEmpty()) {
            MenuItem none = new MenuItem("No recent files");
            none.setDisable(true);
            menu.getItems().add(none);
        }
    }

    private Menu run() {
        RunViewModel run = model.workspace().run();
        MenuItem start = item("run-start", "Start...", Shortcut.START, model::startRun);
        start.disableProperty().bind(model.canStartProperty().not());
        MenuItem pause = item("run-pause", "Pause", Shortcut.PAUSE, run::pause);
        pause.disableProperty().bind(run.canPauseProperty().not());
        MenuItem resume = item("run-resume", "Resume", Shortcut.RESUME, run::resume);
        resume.disableProperty().bind(run.canResumeProperty().not());
        MenuItem stop = item("run-stop", "Stop", Shortcut.STOP, run::stop);
        stop.disableProperty().bind(run.canStopProperty().not());
        Menu menu = new Menu("Run", null, start, pause, resume, stop);
        menu.setId("run-menu");
        return menu;
    }

    /** One radio item per tab, in tab order, kept in step with the tabs and the selected one. */
    private Menu view(TabPane tabs) {
        Menu menu = new Menu("View");
        menu.setId("view-menu");
        ToggleGroup group = new ToggleGroup();
        Runnable fill = () -> {
            menu.getItems().clear();
            group.getToggles().clear();
            for (int i = 0; i < tabs.getTabs().size(); i++) {
                Tab tab = tabs.getTabs().get(i);
                RadioMenuItem item = new RadioMenuItem(tab.getText());
                item.setId("view-" + tab.getId());
                item.setUserData(tab);
                item.setToggleGroup(group);
                item.setSelected(tab.isSelected());
                if (i < 9) {
                    item.setAccelerator(Shortcut.tab(i + 1));
                }
                item.setOnAction(e -> tabs.getSelectionModel().select(tab));
                menu.getItems().add(item);
            }
            if (menu.getItems().isEmpty()) {
                MenuItem none = new MenuItem("No views");
                none.setDisable(true);
                menu.getItems().add(none);
            }
        };
        fill.run();
        tabs.getTabs().addListener((ListChangeListener<Tab>) c -> fill.run());
        tabs.getSelectionModel().selectedItemProperty().addListener((o, was, now) -> group.getToggles().stream()
                .filter(t -> t.getUserData() == now).findFirst().ifPresent(t -> t.setSelected(true)));
        return menu;
    }

    private Menu help() {
        Menu menu = new Menu("Help", null,
                item("help-about", "About evojoint", null, () -> HelpDialogs.about(window.stage())),
                item("help-shortcuts", "Keyboard shortcuts", Shortcut.SHORTCUTS,
                        () -> HelpDialogs.shortcuts(window.stage())),
                item("help-docs", "Documentation", null, window::openDocumentation));
        menu.setId("help-menu");
        return menu;
    }

    /** A menu item whose action's failures reach the status line as one line. */
    private MenuItem item(String id, String text, Shortcut shortcut, Runnable action) {
        MenuItem item = new MenuItem(text);
        if (id != null) {
            item.setId(id);
        }
        if (shortcut != null) {
            item.setAccelerator(shortcut.keys());
        }
        item.setOnAction(e -> {
            try {
                window.commitPendingEdits(); // a value typed without Enter counts, as menu items take no focus
                action.run();
            } catch (RuntimeException ex) {
                model.report(ex);
            }
        });
        return item;
    }

    private static String stem(Path p) {
        String name = p.getFileName().toString();
        return name.endsWith(".json") ? name.substring(0, name.length() - 5) : name;
    }
}
