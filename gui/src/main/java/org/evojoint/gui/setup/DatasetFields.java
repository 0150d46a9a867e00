package org.evojoint.gui.setup;

import java.util.List;

import javafx.beans.Observable;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.LongProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleDoubleProperty;
import javafx.beans.property.SimpleIntegerProperty;
import javafx.beans.property.SimpleLongProperty;
import javafx.beans.property.SimpleObjectProperty;

import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;

/**
 * Every key of the {@code dataset} section as a property, for {@link SetupViewModel}. The sampler is its kind
 * and the twist range of {@code swing-twist}, which is kept while another sampler is chosen; the boundary band is
 * likewise kept while there is no boundary share. {@link #show} sets
 * them from a section and {@link #build} makes the section from them through core's builder, which checks them
 * with the CLI's messages.
 */
public final class DatasetFields {

    private final ObjectProperty<SamplerSpec.Kind> samplerKind = new SimpleObjectProperty<>(this, "samplerKind");
    private final DoubleProperty twistMinDeg = new SimpleDoubleProperty(this, "twistMinDeg");
    private final DoubleProperty twistMaxDeg = new SimpleDoubleProperty(this, "twistMaxDeg");
    /** {@code dataset.swingSpan}, kept while another sampler is chosen. */
    private final DoubleProperty swingSpan = new SimpleDoubleProperty(this, "swingSpan");
    private final IntegerProperty train = new SimpleIntegerProperty(this, "train");
    private final IntegerProperty validation = new SimpleIntegerProperty(this, "validation");
    private final IntegerProperty test = new SimpleIntegerProperty(this, "test");
    private final ObjectProperty<HemisphereMode> hemisphere = new SimpleObjectProperty<>(this, "hemisphere");
    private final ObjectProperty<TargetKind> target = new SimpleObjectProperty<>(this, "target");
    private final ObjectProperty<TargetHemisphere> targetHemisphere =
            new SimpleObjectProperty<>(this, "targetHemisphere");
    private final ObjectProperty<InputMode> inputMode = new SimpleObjectProperty<>(this, "inputMode");
    /** Null: no balancing (the share is whatever the sampler gives). */
    private final ObjectProperty<Double> invalidShare = new SimpleObjectProperty<>(this, "invalidShare");
    /** Null: no boundary focus (the training split's share near the boundary is whatever the sampler gives). */
    private final ObjectProperty<Double> boundaryShare = new SimpleObjectProperty<>(this, "boundaryShare");
    /** {@code dataset.boundaryBandDeg}, kept while there is no share (the file has it only with one). */
    private final DoubleProperty boundaryBandDeg = new SimpleDoubleProperty(this, "boundaryBandDeg");
    private final LongProperty seed = new SimpleLongProperty(this, "seed");

    DatasetFields() {
    }

    /** Every property, for a listener on all of them. */
    List<Observable> observables() {
        return List.of(samplerKind, twistMinDeg, twistMaxDeg, swingSpan, train, validation, test, hemisphere, target,
                targetHemisphere, inputMode, invalidShare, boundaryShare, boundaryBandDeg, seed);
    }

    void show(DatasetSpec d) {
        samplerKind.set(d.sampler().kind());
        SamplerSpec.SwingTwist twist = d.sampler() instanceof SamplerSpec.SwingTwist st ? st
                : new SamplerSpec.SwingTwist(-180, 180);
        twistMinDeg.set(twist.minDeg());
        twistMaxDeg.set(twist.maxDeg());
        swingSpan.set(d.sampler() instanceof SamplerSpec.Paper p ? p.span() : SamplerSpec.Paper.DEFAULT_SPAN);
        train.set(d.train());
        validation.set(d.validation());
        test.set(d.test());
        hemisphere.set(d.hemisphere());
        target.set(d.target());
        targetHemisphere.set(d.targetHemisphere());
        inputMode.set(d.inputMode());
        invalidShare.set(d.invalidShare().isPresent() ? d.invalidShare().getAsDouble() : null);
        boundaryShare.set(d.boundaryFocus().map(BoundaryFocus::share).orElse(null));
        boundaryBandDeg.set(d.boundaryFocus().map(BoundaryFocus::bandDeg).orElse(BoundaryFocus.DEFAULT_BAND_DEG));
        seed.set(d.seed());
    }

    /** The section these properties describe; throws core's exception for the first key out of range. */
    DatasetSpec build() {
        DatasetSpec.Builder b = DatasetSpec.builder().sampler(sampler()).train(train.get())
                .validation(validation.get()).test(test.get()).hemisphere(hemisphere.get()).target(target.get())
                .targetHemisphere(targetHemisphere.get()).inputMode(inputMode.get()).seed(seed.get());
        Double share = invalidShare.get();
        Double nearShare = boundaryShare.get();
        (share == null ? b.unbalanced() : b.invalidShare(share)).noBoundaryFocus();
        return (nearShare == null ? b : b.boundaryFocus(new BoundaryFocus(nearShare, boundaryBandDeg.get()))).build();
    }

    private SamplerSpec sampler() {
        switch (samplerKind.get() == null ? SamplerSpec.Kind.SWING : samplerKind.get()) {
            case SWING_TWIST: return new SamplerSpec.SwingTwist(twistMinDeg.get(), twistMaxDeg.get());
            case UNIFORM: return new SamplerSpec.Uniform();
            case PAPER: return new SamplerSpec.Paper(swingSpan.get());
            default: return new SamplerSpec.Swing();
        }
    }

    /** The sampler; its twist range is {@link #twistMinDegProperty()} and {@link #twistMaxDegProperty()}. */
    public ObjectProperty<SamplerSpec.Kind> samplerKindProperty() { return samplerKind; }
    /** {@code dataset.swingSpan}; used by {@code paper} only. */
    public DoubleProperty swingSpanProperty() { return swingSpan; }
    /** {@code dataset.twistRangeDeg}'s minimum; used by {@code swing-twist} only. */
    public DoubleProperty twistMinDegProperty() { return twistMinDeg; }
    /** {@code dataset.twistRangeDeg}'s maximum; used by {@code swing-twist} only. */
    public DoubleProperty twistMaxDegProperty() { return twistMaxDeg; }
    public IntegerProperty trainProperty() { return train; }
    public IntegerProperty validationProperty() { return validation; }
    public IntegerProperty testProperty() { return test; }
    public ObjectProperty<HemisphereMode> hemisphereProperty() { return hemisphere; }
    public ObjectProperty<TargetKind> targetProperty() { return target; }
    /** {@code dataset.targetHemisphere}: which quaternion of each corrected orientation the targets stand for. */
    public ObjectProperty<TargetHemisphere> targetHemisphereProperty() { return targetHemisphere; }
    public ObjectProperty<InputMode> inputModeProperty() { return inputMode; }
    /** The exact invalid share of every split; null for none (no balancing). */
    public ObjectProperty<Double> invalidShareProperty() { return invalidShare; }
    /** The training split's exact share of patterns near the boundary; null for none. */
    public ObjectProperty<Double> boundaryShareProperty() { return boundaryShare; }
    /** {@code dataset.boundaryBandDeg}: the band of the boundary share, degrees; used only with a share. */
    public DoubleProperty boundaryBandDegProperty() { return boundaryBandDeg; }
    public LongProperty seedProperty() { return seed; }
}
