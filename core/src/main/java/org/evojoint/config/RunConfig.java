package org.evojoint.config;

import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.quaternion.Vec3;

/**
 * A whole run configuration, resolved: every default filled in, every value checked. Read one with
 * {@link ConfigReader}, write one with {@link ConfigWriter}; the keys are documented in
 * {@code docs/configuration.md}.
 *
 * @param name        a label for reports (may be empty)
 * @param description free text (may be empty)
 * @param limbAxis    the limb's rest direction (unit)
 * @param constraint  the valid region of endpoint directions
 * @param dataset     how patterns are generated
 * @param evolution   the genetic algorithm and the genome
 * @param training    RPROP and weight initialisation
 */
public record RunConfig(String name, String description, Vec3 limbAxis, ConstraintConfig constraint,
                        DatasetSpec dataset, EvolutionConfig evolution, TrainingConfig training) {

    /** A configuration with the default evolution and training sections. */
    public RunConfig(String name, String description, Vec3 limbAxis, ConstraintConfig constraint, DatasetSpec dataset) {
        this(name, description, limbAxis, constraint, dataset, EvolutionConfig.DEFAULT, TrainingConfig.DEFAULT);
    }

    public RunConfig withEvolution(EvolutionConfig e) {
        return new RunConfig(name, description, limbAxis, constraint, dataset, e, training);
    }

    public RunConfig withDataset(DatasetSpec d) {
        return new RunConfig(name, description, limbAxis, constraint, d, evolution, training);
    }

    /** The joint this configuration describes. */
    public Joint joint() {
        return new Joint(Limb.along(limbAxis), constraint.build());
    }
}
