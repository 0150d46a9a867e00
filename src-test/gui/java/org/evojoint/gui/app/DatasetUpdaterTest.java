package org.evojoint.gui.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Split;
import org.evojoint.gui.shown.ShownDataset;
import org.evojoint.gui.workspace.Workspace;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/**
 * The shown dataset follows the configuration on a real background thread: a burst of edits generates once, for
 * the last of them, and a result that arrives after a newer request is dropped.
 */
class DatasetUpdaterTest {

    private final ExecutorService pool = Executors.newFixedThreadPool(4);
    /** The UI thread of this test: tasks queue here until {@link #drain()} runs them on the test thread. */
    private final List<Runnable> ui = new ArrayList<>();
    private final Workspace ws = new Workspace(task -> {
        synchronized (ui) {
            ui.add(task);
        }
    }, pool::execute);
    private final List<String> errors = new ArrayList<>();

    @AfterEach
    void stop() {
        pool.shutdownNow();
    }

    private void drain() throws InterruptedException {
        pool.shutdown();
        assertThat(pool.awaitTermination(30, TimeUnit.SECONDS)).isTrue();
        List<Runnable> tasks;
        synchronized (ui) {
            tasks = new ArrayList<>(ui);
            ui.clear();
        }
        tasks.forEach(Runnable::run);
    }

    private static RunConfig withTrain(int train) {
        return AppFixtures.tiny(1).toBuilder().dataset(d -> d.train(train)).build();
    }

    @Test
    void aBurstOfEditsGeneratesOnceForTheLast() throws InterruptedException {
        DatasetUpdater updater = new DatasetUpdater(ws, 200, errors::add);
        List<ShownDataset> shown = new ArrayList<>();
        ws.datasetProperty().addListener((o, was, now) -> shown.add(now));

        for (int train = 10; train <= 50; train += 10) {
            updater.configChanged(withTrain(train));
        }
        drain();

        assertThat(shown).hasSize(1);
        assertThat(shown.get(0).dataset().split(Split.TRAIN).size()).isEqualTo(50);
        assertThat(shown.get(0).label()).isEqualTo("tiny-app");
        assertThat(errors).isEmpty();
    }

    @Test
    void anOlderResultArrivingLateIsDropped() throws InterruptedException {
        DatasetUpdater updater = new DatasetUpdater(ws, 0, errors::add);
        updater.configOpened(withTrain(40));
        updater.configOpened(withTrain(70)); // both generate; only the newer may be shown
        drain();

        assertThat(ws.datasetProperty().get().dataset().split(Split.TRAIN).size()).isEqualTo(70);
    }

    @Test
    void aDatasetThatCannotBeMadeIsOneLine() throws InterruptedException {
        DatasetUpdater updater = new DatasetUpdater(ws, 0, errors::add);
        // only valid patterns asked of a half-degree cone, which almost no draw falls inside
        RunConfig impossible = AppFixtures.tiny(1).toBuilder().constraint(new ConstraintConfig.Cone(Vec3.Y, 0.5))
                .dataset(d -> d.invalidShare(0.0)).build();
        updater.configOpened(impossible);
        drain();

        assertThat(ws.datasetProperty().get()).isNull();
        assertThat(errors).hasSize(1);
        assertThat(errors.get(0)).startsWith("dataset: ").doesNotContain("\n");
    }
}
