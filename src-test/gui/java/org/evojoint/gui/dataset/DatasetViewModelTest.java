package org.evojoint.gui.dataset;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleObjectProperty;

import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.Pca;
import org.evojoint.dataset.Split;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.shown.ShownDataset;
import org.junit.jupiter.api.Test;

/** Counts and PCA of the regular sample's dataset, equal to core's; choices, too few patterns, stale results. */
class DatasetViewModelTest {

    private final ObjectProperty<ShownDataset> dataset = new SimpleObjectProperty<>();

    @Test
    void theTableHoldsCoresPcaOfAllPatternsInTheCliFormats() {
        DatasetViewModel vm = new DatasetViewModel(dataset, UiThread.sameThread(), Background.inline());
        ShownDataset shown = RegularSample.dataset();

        dataset.set(shown);

        Pca expected = Pca.of(shown.dataset().all());
        assertThat(vm.pcaProperty().get()).usingRecursiveComparison().isEqualTo(expected);
        assertThat(vm.components()).hasSize(4);
        for (int i = 0; i < 4; i++) {
            PcaRow r = vm.components().get(i);
            assertThat(r.component()).isEqualTo(i + 1);
            assertThat(r.eigenvalue()).isEqualTo(expected.eigenvalues()[i]);
            assertThat(r.contribution()).isEqualTo(expected.contributions()[i]);
            assertThat(r.angleToIdentity()).isEqualTo(expected.angleToIdentityDeg(i));
            assertThat(r.eigenvector()).containsExactly(expected.eigenvectors()[i]);
            // the formats of evojoint pca's table
            assertThat(r.eigenvalueText()).isEqualTo(String.format(Locale.ROOT, "%.6g", expected.eigenvalues()[i]));
            assertThat(r.contributionText()).isEqualTo(String.format(Locale.ROOT, "%.3f%%", expected.contributions()[i]));
        }
        // swing about Y: the last component is the Y axis, with eigenvalue 0, half a turn from the identity
        assertThat(vm.components().get(3).eigenvectorText()).isEqualTo("(+0.000000, +0.000000, +1.000000, +0.000000)");
        assertThat(vm.components().get(3).angleText()).isEqualTo("180.0000");
        assertThat(vm.summaryProperty().get()).startsWith(String.format(Locale.ROOT,
                "2500 patterns; variance of the contributions %.4f (population variance %.4f)",
                expected.contributionVariance(), expected.contributionPopulationVariance()));
        assertThat(vm.messageProperty().get()).isEmpty();
        assertThat(vm.busyProperty().get()).isFalse();
        assertThat(vm.titleProperty().get()).startsWith("Dataset of regular-cone-20.json: ");
    }

    @Test
    void countsPerSplitAreTheDatasetsWithAllAsTheirSum() {
        DatasetViewModel vm = new DatasetViewModel(dataset, UiThread.sameThread(), Background.inline());
        Dataset d = RegularSample.dataset().dataset();

        dataset.set(RegularSample.dataset());

        assertThat(vm.counts()).extracting(SplitCounts::split).containsExactly("train", "validation", "test", "all");
        for (int i = 0; i < 3; i++) {
            Split s = Split.values()[i];
            assertThat(vm.counts().get(i).patterns()).isEqualTo(d.split(s).size());
            assertThat(vm.counts().get(i).invalid()).isEqualTo(d.split(s).invalidCount());
            assertThat(vm.counts().get(i).excluded()).isEqualTo(d.excluded(s));
        }
        SplitCounts all = vm.counts().get(3);
        assertThat(all.patterns()).isEqualTo(2500);
        assertThat(all.invalid()).isEqualTo(d.all().invalidCount());
        assertThat(all.valid()).isEqualTo(2500 - d.all().invalidCount());
        assertThat(all.invalidShareText()).isEqualTo(String.format(Locale.ROOT, "%.2f%%", 100 * d.all().invalidShare()));
    }

    @Test
    void choosingASplitAnalysesItsPatternsOnly() {
        DatasetViewModel vm = new DatasetViewModel(dataset, UiThread.sameThread(), Background.inline());
        dataset.set(RegularSample.dataset());

        vm.patternsProperty().set(PatternChoice.VALIDATION);

        assertThat(vm.pcaProperty().get()).usingRecursiveComparison()
                .isEqualTo(Pca.of(RegularSample.dataset().dataset().validation()));
        assertThat(vm.pcaProperty().get().patterns()).isEqualTo(500);
    }

    @Test
    void fewerThanTwoPatternsGiveTheCliReasonInsteadOfAPca() {
        DatasetViewModel vm = new DatasetViewModel(dataset, UiThread.sameThread(), Background.inline());
        Dataset trainOnly = new Dataset(Map.of(Split.TRAIN, RegularSample.dataset().dataset().train()), Map.of());
        dataset.set(new ShownDataset(trainOnly, RegularSample.dataset().joint(), "train only"));

        vm.patternsProperty().set(PatternChoice.TEST);

        assertThat(vm.pcaProperty().get()).isNull();
        assertThat(vm.components()).isEmpty();
        assertThat(vm.messageProperty().get()).isEqualTo("the test patterns number 0; PCA needs at least 2");
        vm.patternsProperty().set(PatternChoice.TRAIN);
        assertThat(vm.pcaProperty().get().patterns()).isEqualTo(1000);
    }

    @Test
    void theWorkRunsOnTheBackgroundAndAStaleResultIsDropped() {
        List<Runnable> queued = new ArrayList<>();
        DatasetViewModel vm = new DatasetViewModel(dataset, UiThread.sameThread(), queued::add);
        dataset.set(RegularSample.dataset());
        assertThat(vm.busyProperty().get()).isTrue();
        assertThat(vm.messageProperty().get()).isEqualTo("computing the PCA of the all patterns");

        vm.patternsProperty().set(PatternChoice.TRAIN);
        queued.get(1).run();
        queued.get(0).run(); // the PCA of all patterns arrives after the train PCA: dropped

        assertThat(vm.pcaProperty().get().patterns()).isEqualTo(1000);
        assertThat(vm.busyProperty().get()).isFalse();
        dataset.set(null);
        assertThat(vm.counts()).isEmpty();
        assertThat(vm.titleProperty().get()).isEqualTo(DatasetViewModel.NO_DATASET);
        assertThat(vm.pcaProperty().get()).isNull();
    }
}
