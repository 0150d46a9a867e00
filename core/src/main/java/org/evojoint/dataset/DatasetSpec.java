package org.evojoint.dataset;

import static org.evojoint.io.Checks.intIn;
import static org.evojoint.io.Checks.numberIn;
import static org.evojoint.io.Checks.present;

import java.util.Optional;
import java.util.OptionalDouble;

import org.evojoint.io.InvalidValueException;

/**
 * What to generate (the {@code dataset} section of a configuration): the sampler, split sizes, input hemisphere,
 * target representation, optional balancing of the invalid share or of the training split's share of patterns
 * near the boundary, the seed, and the networks' input mode.
 * Immutable; the values validate themselves (messages name the {@code dataset} key), and {@link #toBuilder()}
 * changes single keys.
 *
 * @param train        training patterns, in [1, {@link #MAX_SPLIT}]
 * @param validation   validation patterns, in [0, {@link #MAX_SPLIT}]
 * @param test         test patterns, in [0, {@link #MAX_SPLIT}]
 * @param invalidShare when present, each split has exactly {@code round(share * size)} invalid patterns
 *                     (rejection sampling), a share in [0, 1]; when empty, the share is whatever the sampler gives
 * @param inputMode    what the networks trained on this dataset are fed ({@link InputMode}); the generated
 *                     patterns are the same either way
 * @param targetHemisphere which of the two quaternions of each corrected orientation the targets stand for
 *                     ({@link TargetHemisphere}); the inputs are the same either way. Only {@code input} with
 *                     target {@code endpoint}, whose targets are directions
 * @param boundaryFocus when present, the training split's exact share of patterns near the boundary
 *                     ({@link BoundaryFocus}); the other splits are drawn as without it. Not with
 *                     {@code invalidShare}: the two quotas would need a joint one over four classes
 */
public record DatasetSpec(SamplerSpec sampler, int train, int validation, int test, HemisphereMode hemisphere,
                          TargetKind target, OptionalDouble invalidShare, long seed, InputMode inputMode,
                          TargetHemisphere targetHemisphere, Optional<BoundaryFocus> boundaryFocus) {

    /** Without a boundary focus: every split as the sampler gives it (or balanced by {@code invalidShare}). */
    public DatasetSpec(SamplerSpec sampler, int train, int validation, int test, HemisphereMode hemisphere,
                       TargetKind target, OptionalDouble invalidShare, long seed, InputMode inputMode,
                       TargetHemisphere targetHemisphere) {
        this(sampler, train, validation, test, hemisphere, target, invalidShare, seed, inputMode, targetHemisphere,
                Optional.empty());
    }

    /** With targets on the input's hemisphere, {@link TargetHemisphere#INPUT}. */
    public DatasetSpec(SamplerSpec sampler, int train, int validation, int test, HemisphereMode hemisphere,
                       TargetKind target, OptionalDouble invalidShare, long seed, InputMode inputMode) {
        this(sampler, train, validation, test, hemisphere, target, invalidShare, seed, inputMode,
                TargetHemisphere.INPUT);
    }

    /** Fed the swing, {@link InputMode#SWING} (the default until issue 9's family fed the limb direction). */
    public DatasetSpec(SamplerSpec sampler, int train, int validation, int test, HemisphereMode hemisphere,
                       TargetKind target, OptionalDouble invalidShare, long seed) {
        this(sampler, train, validation, test, hemisphere, target, invalidShare, seed, InputMode.SWING);
    }

    /** Largest split size accepted (patterns), to catch typos before they exhaust memory. */
    public static final int MAX_SPLIT = 10_000_000;

    /**
     * The defaults (the {@code evojoint} profile's): swing sampling, 1000/500/1000 patterns, as sampled, the nearest
     * valid limb direction as the target ({@link TargetKind#ENDPOINT}, which issue 9's ablations found the better
     * target with Lamarckian inheritance), no balancing, seed 1, and networks fed the limb direction
     * ({@link InputMode#DIRECTION}, which issue 9's family fed lower errors than the swing). The {@code paper}
     * profile's target is the correction and its input the orientation itself.
     */
    public static final DatasetSpec DEFAULT = new DatasetSpec(new SamplerSpec.Swing(), 1000, 500, 1000,
            HemisphereMode.AS_SAMPLED, TargetKind.ENDPOINT, OptionalDouble.empty(), 1, InputMode.DIRECTION);

    public DatasetSpec {
        present("dataset.sampler", sampler);
        intIn("dataset.train", train, 1, MAX_SPLIT);
        intIn("dataset.validation", validation, 0, MAX_SPLIT);
        intIn("dataset.test", test, 0, MAX_SPLIT);
        present("dataset.hemisphere", hemisphere);
        present("dataset.target", target);
        present("dataset.invalidShare", invalidShare);
        present("dataset.inputMode", inputMode);
        present("dataset.targetHemisphere", targetHemisphere);
        present("dataset.boundaryShare", boundaryFocus);
        if (invalidShare.isPresent()) {
            numberIn("dataset.invalidShare", invalidShare.getAsDouble(), 0, 1);
        }
        if (target == TargetKind.ENDPOINT && targetHemisphere == TargetHemisphere.CANONICAL) {
            throw new InvalidValueException("dataset.targetHemisphere", "\"canonical\" cannot be combined with"
                    + " dataset.target \"endpoint\" (a limb direction has no second quaternion); use \"input\"");
        }
        if (invalidShare.isPresent() && boundaryFocus.isPresent()) {
            throw new InvalidValueException("dataset.boundaryShare", "cannot be combined with dataset.invalidShare"
                    + " (each fixes the training split's classes on its own); set one of them");
        }
    }

    public int size(Split split) {
        switch (split) {
            case TRAIN: return train;
            case VALIDATION: return validation;
            default: return test;
        }
    }

    /** A builder starting from these values. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** A builder starting from {@link #DEFAULT}. */
    public static Builder builder() {
        return new Builder(DEFAULT);
    }

    /** Changes keys of a {@link DatasetSpec} one at a time; {@link #build()} validates the result. */
    public static final class Builder {
        private SamplerSpec sampler;
        private int train, validation, test;
        private HemisphereMode hemisphere;
        private TargetKind target;
        private OptionalDouble invalidShare;
        private long seed;
        private InputMode inputMode;
        private TargetHemisphere targetHemisphere;
        private Optional<BoundaryFocus> boundaryFocus;

        private Builder(DatasetSpec d) {
            sampler = d.sampler;
            train = d.train;
            validation = d.validation;
            test = d.test;
            hemisphere = d.hemisphere;
            target = d.target;
            invalidShare = d.invalidShare;
            seed = d.seed;
            inputMode = d.inputMode;
            targetHemisphere = d.targetHemisphere;
            boundaryFocus = d.boundaryFocus;
        }

        /** The sampler, and with it the twist range of {@code swing-twist}. */
        public Builder sampler(SamplerSpec v) {
            sampler = v;
            return this;
        }

        public Builder train(int v) {
            train = v;
            return this;
        }

        public Builder validation(int v) {
            validation = v;
            return this;
        }

        public Builder test(int v) {
            test = v;
            return this;
        }

        /** All three split sizes. */
        public Builder splits(int train, int validation, int test) {
            return train(train).validation(validation).test(test);
        }

        public Builder hemisphere(HemisphereMode v) {
            hemisphere = v;
            return this;
        }

        public Builder target(TargetKind v) {
            target = v;
            return this;
        }

        /** Which quaternion of each corrected orientation the targets stand for. */
        public Builder targetHemisphere(TargetHemisphere v) {
            targetHemisphere = v;
            return this;
        }

        /** Balancing: exactly this share of invalid patterns in every split. */
        public Builder invalidShare(double v) {
            invalidShare = OptionalDouble.of(v);
            return this;
        }

        /** No balancing: the share is whatever the sampler gives. */
        public Builder unbalanced() {
            invalidShare = OptionalDouble.empty();
            return this;
        }

        /** The training split's exact share of patterns near the boundary. */
        public Builder boundaryFocus(BoundaryFocus v) {
            boundaryFocus = Optional.of(v);
            return this;
        }

        /** No boundary focus: the training split's share near the boundary is whatever the sampler gives. */
        public Builder noBoundaryFocus() {
            boundaryFocus = Optional.empty();
            return this;
        }

        public Builder seed(long v) {
            seed = v;
            return this;
        }

        /** What networks trained on the dataset are fed. */
        public Builder inputMode(InputMode v) {
            inputMode = v;
            return this;
        }

        public DatasetSpec build() {
            return new DatasetSpec(sampler, train, validation, test, hemisphere, target, invalidShare, seed,
                    inputMode, targetHemisphere, boundaryFocus);
        }
    }
}
