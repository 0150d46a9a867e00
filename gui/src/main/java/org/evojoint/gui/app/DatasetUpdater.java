package org.evojoint.gui.app;

import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import java.util.function.Supplier;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.RunConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.gui.shown.ShownDataset;
import org.evojoint.gui.workspace.Workspace;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Vec3;

/**
 * Keeps the workspace's dataset in step with what is open: generated on the background for the configuration (a
 * burst of edits is waited out, so that typing a number generates once), read from a run directory's
 * {@code dataset.csv}, or made for a net's joint. Only the newest request may set the dataset: a slow generation
 * finishing after a newer one is dropped.
 */
final class DatasetUpdater {

    /** The joint a dataset is for, with unit directions, so that a config and a net file compare equal. */
    record JointKey(Vec3 limbAxis, ConstraintConfig constraint) {

        static JointKey of(Vec3 limbAxis, ConstraintConfig c) {
            return new JointKey(limbAxis.normalize(), c.withUnitDirections());
        }
    }

    private final Workspace workspace;
    private final long debounceMillis;
    private final Consumer<String> errors;
    private final AtomicLong latest = new AtomicLong();
    /** What the dataset this updater last set was made for (UI thread only); null before the first. */
    private JointKey shownJoint;
    private DatasetSpec shownSpec;
    private ShownDataset shown;

    /**
     * @param debounceMillis how long a configuration must stay unchanged before its dataset is generated
     * @param errors         receives a one-line message when a dataset cannot be made (UI thread)
     */
    DatasetUpdater(Workspace workspace, long debounceMillis, Consumer<String> errors) {
        this.workspace = workspace;
        this.debounceMillis = debounceMillis;
        this.errors = errors;
    }

    /** Generates the dataset of {@code config} after the debounce delay, unless it is the one already shown. */
    void configChanged(RunConfig config) {
        JointKey joint = JointKey.of(config.limbAxis(), config.constraint());
        if (isShown(joint, config.dataset())) {
            latest.incrementAndGet(); // an edit back to the shown dataset's keys: a pending generation is stale
            return;
        }
        submit(debounceMillis, joint, config.dataset(),
                () -> DatasetGenerator.generate(config.joint(), config.dataset()), config.joint(), label(config));
    }

    /** Generates the dataset of {@code config} at once (a configuration just opened). */
    void configOpened(RunConfig config) {
        submit(0, JointKey.of(config.limbAxis(), config.constraint()), config.dataset(),
                () -> DatasetGenerator.generate(config.joint(), config.dataset()), config.joint(), label(config));
    }

    /** Reads a run directory's dataset file, for the joint of its configuration. */
    void runOpened(RunConfig config, Path csv) {
        submit(0, JointKey.of(config.limbAxis(), config.constraint()), config.dataset(), () -> DatasetCsv.read(csv),
                config.joint(), csv.toString());
    }

    /**
     * Reads a dataset file (as {@code evojoint dataset} writes it) as patterns of the joint of {@code limbAxis} and
     * {@code constraint}, as {@code evojoint eval NET --data FILE} reads it for the net's joint.
     */
    void fileOpened(Path csv, Vec3 limbAxis, ConstraintConfig constraint) {
        Joint j = new Joint(Limb.along(limbAxis), constraint.build());
        submit(0, JointKey.of(limbAxis, constraint), null, () -> DatasetCsv.read(csv), j, csv.getFileName().toString());
    }

    /**
     * For a net just opened: when no dataset is shown or the shown one is for another joint, generates the default
     * dataset ({@link DatasetSpec#DEFAULT} with the net's target, target hemisphere and input mode) for the net's
     * joint.
     */
    void netOpened(NetFile net, String label) {
        JointKey joint = JointKey.of(net.limbAxis(), net.constraint());
        boolean sameJoint = shown != null && shown == workspace.datasetProperty().get() && joint.equals(shownJoint);
        if (sameJoint) {
            return;
        }
        DatasetSpec spec = DatasetSpec.DEFAULT.toBuilder().target(net.target())
                .targetHemisphere(net.targetHemisphere()).inputMode(net.inputMode()).build();
        Joint j = net.joint();
        submit(0, joint, spec, () -> DatasetGenerator.generate(j, spec), j, "default dataset for " + label);
    }

    private boolean isShown(JointKey joint, DatasetSpec spec) {
        return shown != null && shown == workspace.datasetProperty().get() && joint.equals(shownJoint)
                && spec.equals(shownSpec);
    }

    private static String label(RunConfig c) {
        return c.name().isBlank() ? "the configuration's dataset" : c.name();
    }

    private void submit(long delay, JointKey joint, DatasetSpec spec, Supplier<Dataset> make, Joint j, String label) {
        long request = latest.incrementAndGet();
        workspace.background().execute(() -> {
            if (delay > 0) {
                try {
                    Thread.sleep(delay);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return;
                }
            }
            if (latest.get() != request) {
                return;
            }
            try {
                Dataset d = make.get();
                workspace.ui().execute(() -> {
                    if (latest.get() == request) {
                        shown = new ShownDataset(d, j, label);
                        shownJoint = joint;
                        shownSpec = spec;
                        workspace.datasetProperty().set(shown);
                    }
                });
            } catch (RuntimeException | OutOfMemoryError e) {
                String message = ErrorMessages.of(e);
                workspace.ui().execute(() -> {
                    if (latest.get() == request) {
                        errors.accept("dataset: " + message);
                    }
                });
            }
        });
    }
}
