package org.evojoint.gui.app;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.Clock;
import java.util.Comparator;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import javax.imageio.ImageIO;

import javafx.application.Platform;
import javafx.scene.Scene;
import javafx.scene.control.Tab;
import javafx.scene.image.PixelFormat;
import javafx.scene.image.WritableImage;
import javafx.stage.Stage;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.Member;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.experiment.RunView;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.run.RunState;
import org.evojoint.gui.shown.ShownMember;
import org.evojoint.gui.workspace.Workspace;

/**
 * Saves a screenshot of every view of the main window with real data, as {@code <out>/<tab id>.png}: it opens the
 * regular sample, evolves it briefly (a few generations of a small population, in a temporary directory), shows the
 * run's best net and best member, then selects each tab in turn and snapshots the window. Tabs added to the window
 * later are captured without a change here. Run by {@code scripts/screenshots.sh} (Xvfb, {@code -Dprism.forceGPU=true}
 * for the 3D views).
 *
 * <p>Usage: {@code Screenshots [OUT_DIR]} (default {@code docs/images}); the project directory is found from the
 * jar's location, or is the working directory.
 */
public final class Screenshots {

    private static final long RUN_TIMEOUT_SECONDS = 300;
    private static final long SETTLE_MILLIS = 1500;
    /** The window's views (set on the FX thread by {@link #open}, read after it). */
    private static volatile Views views;

    private Screenshots() {
    }

    public static void main(String[] args) throws Exception {
        Path out = Path.of(args.length > 0 ? args[0] : "docs/images").toAbsolutePath();
        Path project = Samples.projectDirectory().orElse(Path.of("").toAbsolutePath());
        Path sample = project.resolve("samples").resolve("regular-cone-20.json");
        Path scratch = Files.createTempDirectory("evojoint-screenshots");
        Files.createDirectories(out);
        Platform.startup(() -> { });
        try {
            MainWindow window = fx(() -> open(scratch));
            MainViewModel model = window.model();
            Workspace ws = model.workspace();
            check(fx(() -> model.newFromSample(sample)), model);
            Path run = scratch.resolve("run");
            fx(() -> {
                // a short but real evolution: every chart and the table get a few points
                ws.setup().generationsProperty().set(6);
                ws.setup().populationProperty().set(8);
                ws.setup().maxEpochsProperty().set(60);
                ws.threadsProperty().set(Math.max(1, Runtime.getRuntime().availableProcessors()));
                return true;
            });
            check(fx(() -> model.startRun(run)), model);
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(RUN_TIMEOUT_SECONDS);
            while (fx(() -> ws.run().getState()) != RunState.COMPLETED) {
                RunState s = fx(() -> ws.run().getState());
                if (s == RunState.FAILED || System.nanoTime() > deadline) {
                    throw new IllegalStateException("the screenshot run did not complete (" + s + "): "
                            + fx(() -> ws.run().errorProperty().get()));
                }
                Thread.sleep(200);
            }
            check(fx(() -> model.openNet(run.resolve(EvolutionRun.BEST_NET))), model);
            fx(() -> selectBest(ws, run));
            fx(() -> model.info("the regular sample, a 6-generation run of 8 networks, and its best net"));
            Thread.sleep(SETTLE_MILLIS); // the dataset regenerated for the edited sizes, on the background
            int tabs = fx(() -> window.tabs().getTabs().size());
            if (tabs == 0) {
                System.err.println("screenshots: the window has no views to capture");
            }
            for (int i = 0; i < tabs; i++) {
                int index = i;
                Tab tab = fx(() -> window.tabs().getTabs().get(index));
                prepare(tab.getId(), project, model);
                fx(() -> {
                    window.tabs().getSelectionModel().select(tab);
                    return true;
                });
                Thread.sleep(SETTLE_MILLIS);
                Path file = out.resolve(tab.getId() + ".png");
                write(fx(() -> window.stage().getScene().snapshot(null)), file);
                System.out.println("screenshots: " + file);
            }
        } finally {
            Platform.exit();
            delete(scratch);
        }
        System.exit(0);
    }

    /**
     * Before the 3D view: the bundled irregular shoulder's net (trained with the full Table I budget, unlike the
     * short run above) with a dataset of its joint, which the dataset view shows too; before the track view, the
     * sample track through that net.
     */
    private static void prepare(String tabId, Path project, MainViewModel model) throws Exception {
        Path samples = project.resolve("samples");
        if (tabId.equals("limb")) {
            check(fx(() -> model.openNet(samples.resolve("nets").resolve("irregular-shoulder.net.json"))), model);
        } else if (tabId.equals("track")) {
            fx(() -> {
                views.track().model().open(samples.resolve("tracks").resolve("shoulder-circuit.csv"));
                return true;
            });
        } else {
            return;
        }
        Thread.sleep(4 * SETTLE_MILLIS); // a dataset, a batch evaluation or a track correction on the background
    }

    private static MainWindow open(Path scratch) {
        Stage stage = new Stage();
        Workspace ws = new Workspace(FxThread.get(), Background.daemonPool());
        Dialogs none = new Dialogs() {
            @Override
            public UnsavedChoice unsavedChanges(String document) {
                return UnsavedChoice.DISCARD;
            }

            @Override
            public boolean quitWhileRunning(Path dir) {
                return true;
            }

            @Override
            public Optional<Path> saveFile(String title, Path suggested) {
                return Optional.empty();
            }

            @Override
            public Optional<Path> openFile(String title) {
                return Optional.empty();
            }

            @Override
            public Optional<Path> openDirectory(String title) {
                return Optional.empty();
            }

            @Override
            public Optional<Path> runDirectory(Path suggested) {
                return Optional.empty();
            }
        };
        // recent files of its own: the screenshots must not change the user's list
        MainViewModel model = new MainViewModel(ws, none, new RecentFiles(scratch.resolve("recent.json")),
                scratch, Clock.systemDefaultZone(), 0);
        MainWindow window = new MainWindow(model, none, stage, null);
        views = Views.install(window);
        stage.setScene(new Scene(window.root(), MainWindow.WIDTH, MainWindow.HEIGHT));
        stage.show();
        return window;
    }

    /** The run's best member of its last generation, as if selected in the population table. */
    private static boolean selectBest(Workspace ws, Path run) {
        RunView view = RunView.read(run);
        RunConfig c = view.config();
        view.lastGeneration().ifPresent(g -> {
            Member best = g.members().stream().max(Comparator.comparingDouble(Member::fitness)).orElseThrow();
            ws.memberProperty().set(new ShownMember(best, EvolutionRun.genomeLayout(c),
                    g.number(), 1));
        });
        return true;
    }

    private static void delete(Path dir) throws IOException {
        try (Stream<Path> files = Files.walk(dir)) {
            for (Path p : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }

    private static void check(boolean ok, MainViewModel model) {
        if (!ok) {
            throw new IllegalStateException("screenshots: " + model.statusProperty().get());
        }
    }

    private static <T> T fx(Callable<T> task) throws Exception {
        CompletableFuture<T> f = new CompletableFuture<>();
        Platform.runLater(() -> {
            try {
                f.complete(task.call());
            } catch (Throwable t) {
                f.completeExceptionally(t);
            }
        });
        return f.get(60, TimeUnit.SECONDS);
    }

    private static void write(WritableImage image, Path file) throws IOException {
        int w = (int) image.getWidth(), h = (int) image.getHeight();
        int[] argb = new int[w * h];
        image.getPixelReader().getPixels(0, 0, w, h, PixelFormat.getIntArgbInstance(), argb, 0, w);
        BufferedImage b = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        b.setRGB(0, 0, w, h, argb, 0, w);
        Path tmp = file.resolveSibling(file.getFileName() + ".tmp");
        ImageIO.write(b, "png", tmp.toFile());
        Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
    }
}
