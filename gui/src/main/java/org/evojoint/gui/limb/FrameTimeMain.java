package org.evojoint.gui.limb;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;

import javafx.animation.AnimationTimer;
import javafx.application.ConditionalFeature;
import javafx.application.Platform;
import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.stage.Stage;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.netfile.NetFile;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.shown.ShownDataset;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.gui.workspace.Workspace;

/**
 * Measures the 3D limb view's frame time: the view of a sample's net on a dataset with {@code PATTERNS} test
 * patterns, in a 1000 x 700 window, the camera turning by half a degree every frame; after a second of warm-up it
 * records the interval between frames (pulses) for {@code SECONDS} and prints their mean, median, 95th percentile
 * and largest, and the process's CPU time per frame. Run by scripts/frame-time.sh (which starts it under Xvfb when there is no display); JavaFX paces
 * frames at 60 per second unless started with {@code -Djavafx.animation.fullspeed=true}.
 *
 * <p>Usage: {@code FrameTimeMain CONFIG.json NET.json [PATTERNS [SECONDS]]}.
 */
public final class FrameTimeMain {

    private FrameTimeMain() {
    }

    public static void main(String[] args) throws InterruptedException {
        if (args.length < 2) {
            System.err.println("usage: FrameTimeMain CONFIG.json NET.json [PATTERNS [SECONDS]]");
            System.exit(2);
        }
        int patterns = args.length > 2 ? Integer.parseInt(args[2]) : 5000;
        double seconds = args.length > 3 ? Double.parseDouble(args[3]) : 10;
        RunConfig config = ConfigReader.read(Path.of(args[0]));
        Dataset data = DatasetGenerator.generate(config.joint(), config.dataset().toBuilder().test(patterns).build());
        NetFile net = NetFile.read(Path.of(args[1]));
        CountDownLatch done = new CountDownLatch(1);
        Platform.startup(() -> {
            if (!Platform.isSupported(ConditionalFeature.SCENE3D)) {
                System.err.println("frame-time: no 3D support (run under X with -Dprism.forceGPU=true)");
                System.exit(1);
            }
            Workspace w = new Workspace(Platform::runLater, Background.inline());
            w.netProperty().set(new ShownNet(net, Path.of(args[1]).getFileName().toString(), Path.of(args[1])));
            w.datasetProperty().set(new ShownDataset(data, config.joint(), Path.of(args[0]).getFileName().toString()));
            Limb3DView view = new Limb3DView(w);
            Stage stage = new Stage();
            stage.setScene(new Scene((Parent) view.node(), 1000, 700));
            stage.show();
            measure(view, patterns, seconds, done);
        });
        done.await();
        Platform.exit();
    }

    private static void measure(Limb3DView view, int patterns, double seconds, CountDownLatch done) {
        int capacity = (int) (seconds * 2000) + 16;
        long[] intervals = new long[capacity];
        new AnimationTimer() {
            private long start = -1, last = -1, cpu0 = -1;
            private int n;

            @Override
            public void handle(long now) {
                view.sphere().orbit(0.5, 0);
                if (start < 0) {
                    start = now;
                }
                if (now - start > 1_000_000_000L) { // past the warm-up
                    if (cpu0 < 0) {
                        cpu0 = cpuTime();
                    }
                    if (last >= 0 && n < capacity) {
                        intervals[n++] = now - last;
                    }
                    last = now;
                }
                if (now - start > 1_000_000_000L + (long) (seconds * 1e9)) {
                    stop();
                    report(intervals, n, patterns, view, (cpuTime() - cpu0) / 1e6 / Math.max(1, n));
                    done.countDown();
                }
            }
        }.start();
    }

    /**
     * The process's CPU time in nanoseconds: with Mesa's software renderer in-process it counts the rendering too,
     * so that CPU time per frame stays meaningful on a machine whose other processes take the cores.
     */
    private static long cpuTime() {
        return ((com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory
                .getOperatingSystemMXBean()).getProcessCpuTime();
    }

    private static void report(long[] intervals, int n, int patterns, Limb3DView view, double cpuPerFrameMs) {
        long[] s = Arrays.copyOf(intervals, n);
        Arrays.sort(s);
        double mean = Arrays.stream(s).average().orElse(Double.NaN) / 1e6;
        LimbViewModel m = view.model();
        System.out.printf(Locale.ROOT, "%d test patterns (%d mesh faces), %d arc faces, 1000x700, while orbiting:"
                        + " %d frames, frame time mean %.2f ms (%.1f fps), median %.2f ms, 95th percentile %.2f ms,"
                        + " largest %.2f ms; CPU time per frame %.2f ms (all threads, rendering included)%n", patterns, m.testMeshProperty().get().faceCount(),
                m.arcMeshProperty().get().faceCount(), n, mean, 1000 / mean, s[n / 2] / 1e6,
                s[Math.min(n - 1, (int) (n * 0.95))] / 1e6, s[n - 1] / 1e6, cpuPerFrameMs);
    }
}
