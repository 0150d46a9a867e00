package org.evojoint.config;

import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Labeled;
import org.evojoint.training.StopMeasure;

/**
 * A configuration's {@code profile}: the defaults of every key the file does not give. A resolved configuration
 * spells out every key, so a profile matters only when a file is read; {@code config.json} files do not record
 * it. The keys a writer leaves out when they are at their default ({@code dataset.targetHemisphere},
 * {@code dataset.boundaryShare}, {@code training.deadZone}) have the same default in every profile, so a resolved
 * configuration reads back the same under any of them.
 */
public enum Profile implements Labeled {
    /** evojoint's defaults (docs/configuration.md, docs/evolution.md). */
    EVOJOINT("evojoint"),
    /**
     * The paper's protocol as evojoint reads it, the faithful profile of docs/results.md: Table I's settings (20
     * hidden nodes at most), Darwinian inheritance without elitism, the correction as the target, the orientation
     * fed as a quaternion, and Table I's stopping error on the SSE per pattern (SNNS's MSE).
     */
    PAPER("paper");

    private final String label;

    Profile(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    /** The default {@code dataset} section. */
    public DatasetSpec dataset() {
        return this == PAPER
                ? DatasetSpec.DEFAULT.toBuilder().inputMode(InputMode.QUATERNION).target(TargetKind.CORRECTION).build()
                : DatasetSpec.DEFAULT;
    }

    /** The default {@code evolution} section. */
    public EvolutionConfig evolution() {
        return this == PAPER ? EvolutionConfig.TABLE_I : EvolutionConfig.DEFAULT;
    }

    /** The default {@code training} section. */
    public TrainingConfig training() {
        return this == PAPER ? TrainingConfig.DEFAULT.toBuilder().stopMeasure(StopMeasure.SSE_PER_PATTERN).build()
                : TrainingConfig.DEFAULT;
    }
}
