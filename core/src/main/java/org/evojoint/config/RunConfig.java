package org.evojoint.config;

import java.util.function.UnaryOperator;

import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.io.Checks;
import org.evojoint.quaternion.Vec3;

/**
 * A whole run configuration, resolved: every default filled in, every value checked. Read one with
 * {@link ConfigReader}, write one with {@link ConfigWriter}; the keys are documented in
 * {@code docs/configuration.md}. Immutable; the sections validate themselves, this record checks the rules between
 * them ({@code evolution.minEpochs <= training.maxEpochs}), and {@link #toBuilder()} changes single keys.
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

    public RunConfig {
        Checks.present("name", name);
        Checks.present("description", description);
        Checks.present("limb.axis", limbAxis);
        Checks.require(Double.isFinite(limbAxis.norm()) && limbAxis.norm() > 0, "limb.axis",
                "must be a non-zero vector, got " + limbAxis);
        Checks.present("constraint", constraint);
        Checks.present("dataset", dataset);
        Checks.present("evolution", evolution);
        Checks.present("training", training);
        Checks.intIn("evolution.minEpochs", evolution.minEpochs(), 0, training.maxEpochs());
    }

    /** A configuration with the default evolution and training sections. */
    public RunConfig(String name, String description, Vec3 limbAxis, ConstraintConfig constraint, DatasetSpec dataset) {
        this(name, description, limbAxis, constraint, dataset, EvolutionConfig.DEFAULT, TrainingConfig.DEFAULT);
    }

    /** The joint this configuration describes. */
    public Joint joint() {
        return new Joint(Limb.along(limbAxis), constraint.build());
    }

    /** A builder starting from these values. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /**
     * Changes keys of a {@link RunConfig} one at a time, sections whole or key by key
     * ({@code c.toBuilder().evolution(e -> e.seed(7)).build()}); {@link #build()} validates the result.
     */
    public static final class Builder {
        private String name, description;
        private Vec3 limbAxis;
        private ConstraintConfig constraint;
        private DatasetSpec dataset;
        private EvolutionConfig evolution;
        private TrainingConfig training;

        private Builder(RunConfig c) {
            name = c.name;
            description = c.description;
            limbAxis = c.limbAxis;
            constraint = c.constraint;
            dataset = c.dataset;
            evolution = c.evolution;
            training = c.training;
        }

        public Builder name(String v) {
            name = v;
            return this;
        }

        public Builder description(String v) {
            description = v;
            return this;
        }

        public Builder limbAxis(Vec3 v) {
            limbAxis = v;
            return this;
        }

        public Builder constraint(ConstraintConfig v) {
            constraint = v;
            return this;
        }

        public Builder dataset(DatasetSpec v) {
            dataset = v;
            return this;
        }

        /** Changes keys of the dataset section. */
        public Builder dataset(UnaryOperator<DatasetSpec.Builder> edit) {
            dataset = edit.apply(dataset.toBuilder()).build();
            return this;
        }

        public Builder evolution(EvolutionConfig v) {
            evolution = v;
            return this;
        }

        /** Changes keys of the evolution section. */
        public Builder evolution(UnaryOperator<EvolutionConfig.Builder> edit) {
            evolution = edit.apply(evolution.toBuilder()).build();
            return this;
        }

        public Builder training(TrainingConfig v) {
            training = v;
            return this;
        }

        /** Changes keys of the training section. */
        public Builder training(UnaryOperator<TrainingConfig.Builder> edit) {
            training = edit.apply(training.toBuilder()).build();
            return this;
        }

        public RunConfig build() {
            return new RunConfig(name, description, limbAxis, constraint, dataset, evolution, training);
        }
    }
}
