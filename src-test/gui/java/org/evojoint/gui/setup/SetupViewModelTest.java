package org.evojoint.gui.setup;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigException;
import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConfigWriter;
import org.evojoint.config.Connectivity;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.DeadZoneSpec;
import org.evojoint.config.EvolutionConfig;
import org.evojoint.config.RunConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.network.Activation;
import org.evojoint.quaternion.Vec3;
import org.evojoint.training.RpropVariant;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.WeightInit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The setup model without a toolkit: defaults, every key edited, the CLI's messages per key (typed texts too), files,
 * resets, vertex editing, the dirty flag.
 */
class SetupViewModelTest {

    @TempDir
    Path tmp;

    @Test
    void startsFromTableOneDefaultsWithEvojointsChoices() {
        SetupViewModel m = new SetupViewModel();
        assertThat(m.generationsProperty().get()).isEqualTo(50);
        assertThat(m.populationProperty().get()).isEqualTo(20);
        assertThat(m.maxHiddenProperty().get()).isEqualTo(30);
        assertThat(m.evolution().lamarckianProperty().get()).isTrue();
        assertThat(m.targetProperty().get()).isEqualTo(TargetKind.ENDPOINT);
        assertThat(m.maxEpochsProperty().get()).isEqualTo(500);
        assertThat(m.stopErrorProperty().get()).isEqualTo(0.001);
        assertThat(m.validProperty().get()).isTrue();
        assertThat(m.errors()).isEmpty();
        assertThat(m.config()).contains(SetupViewModel.DEFAULT);
        assertThat(m.dirtyProperty().get()).isFalse();
    }

    @Test
    void aBadValueGivesTheCliMessageForItsKeyAndFixingItClearsIt() {
        SetupViewModel m = new SetupViewModel();
        m.populationProperty().set(1);
        String json = ConfigWriter.toJsonString(SetupViewModel.DEFAULT).replace("\"population\" : 20",
                "\"population\" : 1");
        assertThat(json).contains("\"population\" : 1");
        String cli = messageOf(json);
        assertThat(m.errors()).containsOnlyKeys("evolution.population");
        assertThat(m.errors().get("evolution.population")).isEqualTo(cli).startsWith("evolution.population: ");
        assertThat(m.validProperty().get()).isFalse();
        assertThat(m.config()).isEmpty();

        m.populationProperty().set(30);
        assertThat(m.errors()).isEmpty();
        assertThat(m.config().orElseThrow().evolution().population()).isEqualTo(30);
    }

    @Test
    void everyEditedSectionGivesTheCliMessageForItsKey() {
        record Case(String section, String key, double value, java.util.function.Consumer<SetupViewModel> edit) {
        }
        List<Case> cases = List.of(
                new Case("constraint", "radiusDeg", 200, m -> m.coneRadiusDegProperty().set(200)),
                new Case("dataset", "train", 0, m -> m.trainProperty().set(0)),
                new Case("dataset", "invalidShare", 1.5, m -> m.invalidShareProperty().set(1.5)),
                new Case("evolution", "initialDensity", 2, m -> m.initialDensityProperty().set(2)),
                new Case("evolution", "hiddenLayers", 31, m -> m.hiddenLayersProperty().set(31)),
                new Case("evolution", "regularizationWeight", -1, m -> m.regularizationWeightProperty().set(-1)),
                new Case("training", "stopError", -1, m -> m.stopErrorProperty().set(-1)),
                new Case("training", "initialStep", -1, m -> m.initialStepProperty().set(-1)));
        for (Case c : cases) {
            ObjectNode root = ConfigWriter.toJson(SetupViewModel.DEFAULT);
            ((ObjectNode) root.get(c.section())).put(c.key(), c.value());
            String cli = messageOf(root.toString());
            SetupViewModel m = new SetupViewModel();
            c.edit().accept(m);
            assertThat(m.errors()).as(cli).hasSize(1);
            assertThat(m.errors().values()).as(c.key()).containsExactly(cli);
        }
    }

    @Test
    void theEndpointTargetIsOfferedAndRefusedOnTheCanonicalHemisphereAsTheCliRefusesIt() {
        SetupViewModel m = new SetupViewModel();
        m.targetProperty().set(TargetKind.ENDPOINT);
        assertThat(m.errors()).isEmpty();
        assertThat(m.config().orElseThrow().dataset().target()).isEqualTo(TargetKind.ENDPOINT);

        m.dataset().targetHemisphereProperty().set(TargetHemisphere.CANONICAL);
        ObjectNode root = ConfigWriter.toJson(SetupViewModel.DEFAULT);
        ((ObjectNode) root.get("dataset")).put("target", "endpoint").put("targetHemisphere", "canonical");
        assertThat(m.errors()).containsOnlyKeys("dataset.targetHemisphere");
        assertThat(m.errors().get("dataset.targetHemisphere")).isEqualTo(messageOf(root.toString()))
                .contains("dataset.target \"endpoint\"");
        assertThat(m.validProperty().get()).isFalse();
        m.dataset().targetHemisphereProperty().set(TargetHemisphere.INPUT);
        assertThat(m.validProperty().get()).isTrue();
    }

    @Test
    void reportsAnErrorInEverySectionAtOnce() {
        SetupViewModel m = new SetupViewModel();
        m.coneRadiusDegProperty().set(200);
        m.trainProperty().set(0);
        m.generationsProperty().set(0);
        m.maxEpochsProperty().set(0);
        m.limbAxisProperty().set(Vec3.ZERO);
        assertThat(m.errors()).containsOnlyKeys("constraint.radiusDeg", "dataset.train", "evolution.generations",
                "training.maxEpochs", "limb.axis");
        m.trainProperty().set(10);
        assertThat(m.errors()).doesNotContainKey("dataset.train").hasSize(4);
    }

    @Test
    void aSavedFileReadsBackEqualAndCleansTheDirtyFlag() {
        SetupViewModel m = new SetupViewModel();
        m.nameProperty().set("edited");
        m.evolutionSeedProperty().set(42);
        m.invalidShareProperty().set(0.25);
        assertThat(m.dirtyProperty().get()).isTrue();
        Path file = tmp.resolve("edited.json");
        assertThat(m.save(file)).isTrue();
        assertThat(m.dirtyProperty().get()).isFalse();
        RunConfig back = ConfigReader.read(file);
        assertThat(back).isEqualTo(m.config().orElseThrow());
        assertThat(back.evolution().seed()).isEqualTo(42);
        assertThat(back.dataset().invalidShare()).hasValue(0.25);
    }

    @Test
    void anInvalidConfigurationIsNotSaved() {
        SetupViewModel m = new SetupViewModel();
        m.testProperty().set(-1);
        Path file = tmp.resolve("bad.json");
        assertThat(m.save(file)).isFalse();
        assertThat(file).doesNotExist();
        assertThat(m.fileErrorProperty().get()).contains("dataset.test: ");
    }

    @Test
    void loadsEverySampleUnchangedAndCarriesTheKeysItDoesNotEdit() throws Exception {
        List<Path> samples;
        try (Stream<Path> s = Files.list(samplesDir())) {
            samples = s.filter(p -> p.toString().endsWith(".json")).sorted().toList();
        }
        assertThat(samples).isNotEmpty();
        for (Path p : samples) {
            SetupViewModel m = new SetupViewModel();
            assertThat(m.load(p)).as(p.toString()).isTrue();
            assertThat(m.config()).as(p.toString()).contains(ConfigReader.read(p));
            assertThat(m.dirtyProperty().get()).isFalse();
            // an edit keeps every key the form does not edit (description, activations, RPROP constants, ...)
            m.generationsProperty().set(3);
            assertThat(m.config()).contains(ConfigReader.read(p).toBuilder().evolution(e -> e.generations(3)).build());
        }
    }

    @Test
    void thePaperSamplersSpanIsKeptFromTheFile() throws Exception {
        Path p = tmp.resolve("paper-span.json");
        Files.writeString(p, "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 120},"
                + " \"dataset\": {\"sampler\": \"paper\", \"swingSpan\": 3.5}}");
        SetupViewModel m = new SetupViewModel();
        assertThat(m.load(p)).isTrue();
        m.generationsProperty().set(3);

        assertThat(m.config().orElseThrow().dataset().sampler()).isEqualTo(new SamplerSpec.Paper(3.5));
    }

    @Test
    void theDeadZoneFieldsShowTheFilesZoneAndBuildIt() throws Exception {
        Path p = tmp.resolve("dead-zone.json");
        Files.writeString(p, "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 40},"
                + " \"training\": {\"deadZone\": {\"percentile\": 99, \"ratio\": 3, \"validPatterns\": 500}}}");
        SetupViewModel m = new SetupViewModel();
        assertThat(m.training().deadZonePercentileProperty().get()).isNull(); // the default: no zone
        assertThat(m.training().deadZoneValidPatternsProperty().get()).isEqualTo(2000);
        assertThat(m.config().orElseThrow().training().deadZone()).isEmpty();
        assertThat(m.load(p)).isTrue();
        assertThat(m.training().deadZonePercentileProperty().get()).isEqualTo(99);
        assertThat(m.training().deadZoneRatioProperty().get()).isEqualTo(3);
        assertThat(m.training().deadZoneValidPatternsProperty().get()).isEqualTo(500);
        m.generationsProperty().set(3);
        assertThat(m.config().orElseThrow().training().deadZone()).contains(new DeadZoneSpec(99, 3, 500));

        // a blank percentile is no zone; the ratio and the sample's size stay for the next zone
        assertThat(m.commitOptionalNumber("training.deadZone.percentile", "", m.training()
                .deadZonePercentileProperty())).isTrue();
        assertThat(m.config().orElseThrow().training().deadZone()).isEmpty();
        assertThat(m.training().deadZoneRatioProperty().get()).isEqualTo(3);
        assertThat(m.training().deadZoneValidPatternsProperty().get()).isEqualTo(500);
        m.training().deadZoneValidPatternsProperty().set(0);
        assertThat(m.commitOptionalNumber("training.deadZone.percentile", "99.5", m.training()
                .deadZonePercentileProperty())).isTrue();
        RunConfig built = m.config().orElseThrow();
        assertThat(built.training().deadZone()).contains(new DeadZoneSpec(99.5, 3, 0));
        Path saved = tmp.resolve("saved.json");
        assertThat(m.save(saved)).isTrue();
        assertThat(ConfigReader.read(saved)).isEqualTo(built);

        // out of range: the CLI's message, under the field's key
        ObjectNode bad = ConfigWriter.toJson(SetupViewModel.DEFAULT);
        ((ObjectNode) bad.get("training")).putObject("deadZone").put("percentile", 40).put("ratio", 3);
        m.training().deadZonePercentileProperty().set(40.0);
        assertThat(m.errors()).containsOnlyKeys("training.deadZone.percentile");
        assertThat(m.errors().values()).containsExactly(messageOf(bad.toString()));
        m.training().deadZonePercentileProperty().set(99.0);
        m.training().deadZoneValidPatternsProperty().set(-1);
        ((ObjectNode) bad.get("training")).putObject("deadZone").put("percentile", 99).put("ratio", 3)
                .put("validPatterns", -1);
        assertThat(m.errors()).containsOnlyKeys("training.deadZone.validPatterns");
        assertThat(m.errors().values()).containsExactly(messageOf(bad.toString()));
    }

    @Test
    void aBadFileLeavesTheModelUnchangedWithAOneLineError() throws Exception {
        SetupViewModel m = new SetupViewModel();
        m.generationsProperty().set(7);
        Path bad = tmp.resolve("bad.json");
        Files.writeString(bad, "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 0}}");
        assertThat(m.load(bad)).isFalse();
        assertThat(m.fileErrorProperty().get()).isEqualTo(messageOf(Files.readString(bad))).doesNotContain("\n");
        assertThat(m.generationsProperty().get()).isEqualTo(7);
        assertThat(m.dirtyProperty().get()).isTrue();
        assertThat(m.load(tmp.resolve("missing.json"))).isFalse();
        assertThat(m.fileErrorProperty().get()).contains("missing.json");
    }

    @Test
    void editingPolygonVerticesChangesTheConfig() throws Exception {
        SetupViewModel m = new SetupViewModel();
        assertThat(m.load(samplesDir().resolve("irregular-shoulder.json"))).isTrue();
        List<Vec3> original = polygon(m).vertices();

        assertThat(m.moveVertexDown(0)).isTrue();
        assertThat(m.vertices().subList(0, 2)).containsExactly(original.get(1), original.get(0));
        // swapping two neighbours of this polygon makes its boundary cross itself: core says so
        assertThat(m.errors()).containsOnlyKeys("constraint.vertices");
        assertThat(m.moveVertexUp(1)).isTrue();
        assertThat(polygon(m).vertices()).isEqualTo(original);
        assertThat(m.moveVertexUp(0)).isFalse();
        assertThat(m.moveVertexDown(original.size() - 1)).isFalse();

        assertThat(m.removeVertex(11)).isTrue();
        assertThat(polygon(m).vertices()).hasSize(original.size() - 1).doesNotContain(original.get(11));
        m.vertices().add(11, original.get(11));
        assertThat(polygon(m).vertices()).isEqualTo(original);
        assertThat(m.dirtyProperty().get()).isTrue();

        while (m.vertices().size() > 2) {
            m.removeVertex(0);
        }
        assertThat(m.errors()).containsKey("constraint.vertices");
        assertThat(m.validProperty().get()).isFalse();
    }

    @Test
    void switchingToAPolygonBuildsOneFromTheVertices() {
        SetupViewModel m = new SetupViewModel();
        m.shapeProperty().set(ConstraintConfig.Shape.POLYGON);
        assertThat(m.errors()).containsKey("constraint.vertices");
        double s = Math.sqrt(0.5);
        m.addVertex(new Vec3(s, s, 0));
        m.addVertex(new Vec3(0, s, s));
        m.addVertex(new Vec3(-s, s, 0));
        m.addVertex(new Vec3(0, s, -s));
        assertThat(m.errors()).isEmpty();
        assertThat(polygon(m).vertices()).hasSize(4);
        assertThat(polygon(m).center()).isEqualTo(Vec3.Y);
    }

    @Test
    void dirtyAfterAnEditCleanAfterLoadAndNewDefault() throws Exception {
        SetupViewModel m = new SetupViewModel();
        m.trainProperty().set(123);
        assertThat(m.dirtyProperty().get()).isTrue();
        m.newDefault();
        assertThat(m.dirtyProperty().get()).isFalse();
        assertThat(m.trainProperty().get()).isEqualTo(1000);
        m.trainProperty().set(123);
        assertThat(m.load(samplesDir().resolve("regular-cone-20.json"))).isTrue();
        assertThat(m.dirtyProperty().get()).isFalse();
        assertThat(m.errors()).isEmpty();
    }

    @Test
    void everyKeyOfEverySectionIsEditedAndSavedAsTheCliReadsIt() {
        SetupViewModel m = new SetupViewModel();
        m.nameProperty().set("every key");
        m.descriptionProperty().set("each one changed from its default");
        m.limbAxisProperty().set(Vec3.X);
        m.coneCenterProperty().set(new Vec3(0, 0, 1));
        m.coneRadiusDegProperty().set(33);
        m.dataset().samplerKindProperty().set(SamplerSpec.Kind.SWING_TWIST);
        m.dataset().twistMinDegProperty().set(-45);
        m.dataset().twistMaxDegProperty().set(90);
        m.trainProperty().set(11);
        m.validationProperty().set(12);
        m.testProperty().set(13);
        m.hemisphereProperty().set(HemisphereMode.BOTH);
        m.targetProperty().set(TargetKind.CORRECTED);
        m.dataset().targetHemisphereProperty().set(TargetHemisphere.CANONICAL);
        m.inputModeProperty().set(InputMode.QUATERNION);
        m.invalidShareProperty().set(0.3);
        m.datasetSeedProperty().set(-7);
        EvolutionFields e = m.evolution();
        e.generationsProperty().set(9);
        e.populationProperty().set(8);
        e.maxHiddenProperty().set(6);
        e.connectivityProperty().set(Connectivity.LAYERED);
        e.hiddenLayersProperty().set(2);
        e.evolveLinksProperty().set(false);
        e.evolveHiddenProperty().set(false);
        e.evolveEpochsProperty().set(false);
        e.evolveInitialStepProperty().set(true);
        e.evolveActivationsProperty().set(true);
        e.evolveTemplatesProperty().set(true);
        e.activations().setAll(Activation.TANH, Activation.LOGISTIC);
        e.hiddenActivationProperty().set(Activation.TANH);
        e.outputActivationProperty().set(Activation.LOGISTIC);
        e.regularizationWeightProperty().set(0.2);
        e.tournamentSizeProperty().set(3);
        e.winProbabilityProperty().set(0.9);
        e.crossoverRateProperty().set(0.6);
        e.mutationRateProperty().set(0.05);
        e.elitismProperty().set(1);
        e.lamarckianProperty().set(true);
        e.initialDensityProperty().set(0.5);
        e.minEpochsProperty().set(4);
        e.epochBitsProperty().set(5);
        e.seedProperty().set(77);
        TrainingFields t = m.training();
        t.algorithmProperty().set(RpropVariant.RPROP_MINUS);
        t.etaPlusProperty().set(1.3);
        t.etaMinusProperty().set(0.4);
        t.initialStepProperty().set(0.2);
        t.minStepProperty().set(1e-5);
        t.maxStepProperty().set(40);
        t.maxEpochsProperty().set(300);
        t.stopErrorProperty().set(0.01);
        t.stopMeasureProperty().set(StopMeasure.MSE);
        t.weightInitProperty().set(WeightInit.FAN_IN);
        t.initRangeProperty().set(0.3);
        t.hiddenProperty().set(7);
        assertThat(m.errors()).isEmpty();

        RunConfig expected = new RunConfig("every key", "each one changed from its default", Vec3.X,
                new ConstraintConfig.Cone(new Vec3(0, 0, 1), 33),
                DatasetSpec.builder().sampler(new SamplerSpec.SwingTwist(-45, 90)).splits(11, 12, 13)
                        .hemisphere(HemisphereMode.BOTH).target(TargetKind.CORRECTED).inputMode(InputMode.QUATERNION)
                        .targetHemisphere(TargetHemisphere.CANONICAL).invalidShare(0.3).seed(-7).build(),
                EvolutionConfig.builder().generations(9).population(8).maxHidden(6).connectivity(Connectivity.LAYERED)
                        .hiddenLayers(2).evolveLinks(false).evolveHidden(false).evolveEpochs(false)
                        .evolveInitialStep(true).evolveActivations(true).evolveTemplates(true)
                        .activations(Activation.TANH, Activation.LOGISTIC).hiddenActivation(Activation.TANH)
                        .outputActivation(Activation.LOGISTIC).regularizationWeight(0.2).tournamentSize(3)
                        .winProbability(0.9).crossoverRate(0.6).mutationRate(0.05).elitism(1).lamarckian(true)
                        .initialDensity(0.5).minEpochs(4).epochBits(5).seed(77).build(),
                TrainingConfig.builder().algorithm(RpropVariant.RPROP_MINUS).etaPlus(1.3).etaMinus(0.4)
                        .initialStep(0.2).minStep(1e-5).maxStep(40).maxEpochs(300).stopError(0.01)
                        .stopMeasure(StopMeasure.MSE).weightInit(WeightInit.FAN_IN).initRange(0.3).hidden(7).build());
        assertThat(m.config()).contains(expected);
        // every field differs from its default, so a key the model forgot would show here
        assertThat(ConfigWriter.toJsonString(expected)).isNotEqualTo(ConfigWriter.toJsonString(SetupViewModel.DEFAULT));

        Path file = tmp.resolve("every.json");
        assertThat(m.save(file)).isTrue();
        assertThat(ConfigReader.read(file)).isEqualTo(expected);
        SetupViewModel back = new SetupViewModel();
        assertThat(back.load(file)).isTrue();
        assertThat(back.config()).contains(expected);
        assertThat(back.evolution().activations()).containsExactly(Activation.TANH, Activation.LOGISTIC);
        assertThat(back.dataset().twistMaxDegProperty().get()).isEqualTo(90);
    }

    @Test
    void theNewKeysGiveTheCliMessages() {
        record Case(String section, String key, Object value, java.util.function.Consumer<SetupViewModel> edit) {
        }
        List<Case> cases = List.of(
                new Case("evolution", "tournamentSize", 21, m -> m.evolution().tournamentSizeProperty().set(21)),
                new Case("evolution", "winProbability", 0, m -> m.evolution().winProbabilityProperty().set(0)),
                new Case("evolution", "crossoverRate", 2, m -> m.evolution().crossoverRateProperty().set(2)),
                new Case("evolution", "mutationRate", -0.5, m -> m.evolution().mutationRateProperty().set(-0.5)),
                new Case("evolution", "elitism", 20, m -> m.evolution().elitismProperty().set(20)),
                new Case("evolution", "epochBits", 0, m -> m.evolution().epochBitsProperty().set(0)),
                new Case("training", "etaPlus", 1, m -> m.training().etaPlusProperty().set(1)),
                new Case("training", "etaMinus", 1, m -> m.training().etaMinusProperty().set(1)),
                new Case("training", "minStep", 0.5, m -> m.training().minStepProperty().set(0.5)),
                new Case("training", "maxStep", 0.01, m -> m.training().maxStepProperty().set(0.01)),
                new Case("training", "initRange", -1, m -> m.training().initRangeProperty().set(-1)),
                new Case("training", "hidden", 1001, m -> m.training().hiddenProperty().set(1001)));
        for (Case c : cases) {
            ObjectNode root = ConfigWriter.toJson(SetupViewModel.DEFAULT);
            ((ObjectNode) root.get(c.section())).putPOJO(c.key(), c.value());
            String cli = messageOf(root.toString());
            SetupViewModel m = new SetupViewModel();
            c.edit().accept(m);
            assertThat(m.errors().values()).as(c.key()).containsExactly(cli);
        }
        // the twist range, the activations and the rule between sections
        SetupViewModel m = new SetupViewModel();
        m.dataset().samplerKindProperty().set(SamplerSpec.Kind.SWING_TWIST);
        m.dataset().twistMinDegProperty().set(10);
        m.dataset().twistMaxDegProperty().set(5);
        assertThat(m.errors().values()).containsExactly(messageOf(
                "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 45}, "
                        + "\"dataset\": {\"sampler\": \"swing-twist\", \"twistRangeDeg\": [10, 5]}}"));
        m.dataset().samplerKindProperty().set(SamplerSpec.Kind.UNIFORM);
        assertThat(m.errors()).isEmpty(); // the range applies to swing-twist only
        m.evolution().activations().clear();
        assertThat(m.errors()).containsOnlyKeys("evolution.activations");
        m.evolution().activations().setAll(Activation.TANH);
        m.evolution().minEpochsProperty().set(600);
        assertThat(m.errors()).containsOnlyKeys("evolution.minEpochs");
        m.training().maxEpochsProperty().set(600);
        assertThat(m.errors()).isEmpty();
    }

    @Test
    void aTypedTextThatIsNoNumberGetsTheCliMessageAndKeepsTheConfigurationInvalid() {
        SetupViewModel m = new SetupViewModel();
        assertThat(m.commitInt("dataset.train", "abc", m.trainProperty())).isFalse();
        String cli = messageOf("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 45}, "
                + "\"dataset\": {\"train\": \"abc\"}}");
        assertThat(m.errors()).containsEntry("dataset.train", cli);
        assertThat(cli).isEqualTo("dataset.train: must be an integer, got the string \"abc\"");
        assertThat(m.trainProperty().get()).isEqualTo(1000);
        assertThat(m.validProperty().get()).isFalse();
        // another edit does not clear it: the field still shows the text
        m.populationProperty().set(30);
        assertThat(m.errors()).containsOnlyKeys("dataset.train");

        assertThat(m.commitInt("dataset.train", "1e3", m.trainProperty())).isTrue(); // JSON's integral number
        assertThat(m.errors()).isEmpty();
        assertThat(m.validProperty().get()).isTrue();
        assertThat(m.commitInt("dataset.train", "0", m.trainProperty())).isTrue(); // a number, out of range: core's
        assertThat(m.errors().get("dataset.train")).isEqualTo("dataset.train: must be an integer in [1, 10000000], got 0");

        assertThat(m.commitNumber("training.stopError", "1,5", m.stopErrorProperty())).isFalse();
        assertThat(m.errors()).containsEntry("training.stopError",
                "training.stopError: must be a number, got the string \"1,5\"");
        assertThat(m.commitLong("evolution.seed", "12345678901", m.evolutionSeedProperty())).isTrue();
        assertThat(m.evolutionSeedProperty().get()).isEqualTo(12345678901L);
        assertThat(m.commitInt("evolution.population", "12345678901", m.populationProperty())).isFalse();
        assertThat(m.errors()).containsEntry("evolution.population",
                "evolution.population: is too large, got 12345678901");
        assertThat(m.commitOptionalNumber("dataset.invalidShare", " ", m.invalidShareProperty())).isTrue();
        assertThat(m.invalidShareProperty().get()).isNull();
        assertThat(m.commitOptionalNumber("dataset.invalidShare", "0.5", m.invalidShareProperty())).isTrue();
        assertThat(m.invalidShareProperty().get()).isEqualTo(0.5);

        assertThat(m.commitDirection("limb.axis", "1", "y", "0", m.limbAxisProperty())).isFalse();
        assertThat(m.errors().get("limb.axis")).isEqualTo(messageOf(
                "{\"limb\": {\"axis\": [1, \"y\", 0]}, \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 45}}"));
        assertThat(m.commitDirection("limb.axis", "0", "0", "0", m.limbAxisProperty())).isTrue();
        assertThat(m.errors().get("limb.axis")).isEqualTo("limb.axis: must be a non-zero vector, got [0.0, 0.0, 0.0]");
    }

    @Test
    void aLoadOrAResetDropsTheRefusedTexts() throws Exception {
        SetupViewModel m = new SetupViewModel();
        m.commitNumber("evolution.crossoverRate", "x", m.evolution().crossoverRateProperty());
        m.commitNumber("training.etaPlus", "x", m.training().etaPlusProperty());
        m.training().maxEpochsProperty().set(7);
        m.evolution().populationProperty().set(3);
        m.resetEvolution();
        assertThat(m.errors()).containsOnlyKeys("training.etaPlus");
        assertThat(m.evolution().populationProperty().get()).isEqualTo(20);
        assertThat(m.dirtyProperty().get()).isTrue();
        m.resetTraining();
        assertThat(m.errors()).isEmpty();
        assertThat(m.config()).contains(SetupViewModel.DEFAULT);
        m.trainProperty().set(5);
        m.resetDataset();
        assertThat(m.trainProperty().get()).isEqualTo(1000);
        m.commitInt("dataset.test", "?", m.testProperty());
        assertThat(m.load(samplesDir().resolve("regular-cone-20.json"))).isTrue();
        assertThat(m.errors()).isEmpty();
    }

    @Test
    void aVertexComponentIsEditedFromItsText() throws Exception {
        SetupViewModel m = new SetupViewModel();
        assertThat(m.load(samplesDir().resolve("irregular-shoulder.json"))).isTrue();
        Vec3 before = m.vertices().get(4);
        assertThat(m.commitVertexComponent(4, 1, "0.4")).isTrue();
        assertThat(m.vertices().get(4)).isEqualTo(new Vec3(before.x(), 0.4, before.z()));
        assertThat(m.errors()).isEmpty();
        assertThat(m.commitVertexComponent(4, 2, "z")).isFalse();
        assertThat(m.errors()).containsOnlyKeys("constraint.vertices[4]");
        assertThat(m.errors().get("constraint.vertices[4]"))
                .isEqualTo("constraint.vertices[4]: components must be finite numbers, got the string \"z\"");
        m.moveVertexUp(2); // the list changed: the refused text's index no longer means that vertex
        assertThat(m.errors()).doesNotContainKey("constraint.vertices[4]");
        assertThat(m.commitVertexComponent(99, 0, "1")).isFalse();
        m.insertVertex(0, Vec3.Z);
        assertThat(m.vertices().get(0)).isEqualTo(Vec3.Z);
        assertThat(m.setVertex(0, Vec3.X)).isTrue();
        assertThat(m.vertices().get(0)).isEqualTo(Vec3.X);
    }

    private static ConstraintConfig.Polygon polygon(SetupViewModel m) {
        return (ConstraintConfig.Polygon) m.config().orElseThrow().constraint();
    }

    @Test
    void theBoundaryShareAndItsBandReachTheConfigurationAndReadBackFromAFile() throws Exception {
        SetupViewModel m = new SetupViewModel();
        DatasetFields d = m.dataset();
        assertThat(d.boundaryShareProperty().get()).isNull();
        assertThat(d.boundaryBandDegProperty().get()).isEqualTo(BoundaryFocus.DEFAULT_BAND_DEG);
        // a band alone is kept, but without a share it is not part of the configuration
        d.boundaryBandDegProperty().set(4);
        assertThat(m.config().orElseThrow().dataset().boundaryFocus()).isEmpty();
        assertThat(m.commitOptionalNumber("dataset.boundaryShare", "0.35", d.boundaryShareProperty())).isTrue();

        RunConfig built = m.config().orElseThrow();
        assertThat(built.dataset().boundaryFocus()).contains(new BoundaryFocus(0.35, 4));
        assertThat(built).isEqualTo(SetupViewModel.DEFAULT.toBuilder()
                .dataset(x -> x.boundaryFocus(new BoundaryFocus(0.35, 4))).build());
        assertThat(m.dirtyProperty().get()).isTrue();
        Path file = tmp.resolve("focus.json");
        assertThat(m.save(file)).isTrue();
        assertThat(ConfigReader.read(file)).isEqualTo(built);

        SetupViewModel loaded = new SetupViewModel();
        assertThat(loaded.load(file)).isTrue();
        assertThat(loaded.dataset().boundaryShareProperty().get()).isEqualTo(0.35);
        assertThat(loaded.dataset().boundaryBandDegProperty().get()).isEqualTo(4);
        assertThat(loaded.config()).contains(built);
        loaded.resetDataset();
        assertThat(loaded.dataset().boundaryShareProperty().get()).isNull();
        assertThat(loaded.dataset().boundaryBandDegProperty().get()).isEqualTo(10);

        // a blank share is none again; the band stays for the next share
        assertThat(m.commitOptionalNumber("dataset.boundaryShare", "", d.boundaryShareProperty())).isTrue();
        assertThat(m.config().orElseThrow().dataset().boundaryFocus()).isEmpty();
        assertThat(d.boundaryBandDegProperty().get()).isEqualTo(4);
    }

    @Test
    void theBoundaryKeysGiveTheCliMessages() {
        ObjectNode both = ConfigWriter.toJson(SetupViewModel.DEFAULT);
        ((ObjectNode) both.get("dataset")).put("invalidShare", 0.5).put("boundaryShare", 0.5);
        ObjectNode band = ConfigWriter.toJson(SetupViewModel.DEFAULT);
        ((ObjectNode) band.get("dataset")).put("boundaryShare", 0.5).put("boundaryBandDeg", 95);
        ObjectNode share = ConfigWriter.toJson(SetupViewModel.DEFAULT);
        ((ObjectNode) share.get("dataset")).put("boundaryShare", 2);

        SetupViewModel m = new SetupViewModel();
        m.invalidShareProperty().set(0.5);
        m.dataset().boundaryShareProperty().set(0.5);
        assertThat(m.errors()).containsOnlyKeys("dataset.boundaryShare");
        assertThat(m.errors().values()).containsExactly(messageOf(both.toString()));
        m.invalidShareProperty().set(null);
        m.dataset().boundaryBandDegProperty().set(95);
        assertThat(m.errors().values()).containsExactly(messageOf(band.toString()));
        m.dataset().boundaryBandDegProperty().set(10);
        m.dataset().boundaryShareProperty().set(2.0);
        assertThat(m.errors().values()).containsExactly(messageOf(share.toString()));
        m.dataset().boundaryShareProperty().set(0.5);
        assertThat(m.errors()).isEmpty();
    }

    private static String messageOf(String json) {
        try {
            ConfigReader.parse(json);
        } catch (ConfigException e) {
            return e.getMessage();
        }
        throw new AssertionError("no error for " + json);
    }

    /** The repository's samples/, found upwards from the working directory as the CLI tests find it. */
    private static Path samplesDir() {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            if (Files.isDirectory(p.resolve("samples")) && Files.exists(p.resolve("pom.xml"))) {
                return p.resolve("samples");
            }
        }
        throw new IllegalStateException("no samples/ above " + Path.of("").toAbsolutePath());
    }
}
