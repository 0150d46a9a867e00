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
import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.RunConfig;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The setup model without a toolkit: defaults, the CLI's messages per key, files, vertex editing, the dirty flag. */
class SetupViewModelTest {

    @TempDir
    Path tmp;

    @Test
    void startsFromTableOneDefaults() {
        SetupViewModel m = new SetupViewModel();
        assertThat(m.generationsProperty().get()).isEqualTo(50);
        assertThat(m.populationProperty().get()).isEqualTo(20);
        assertThat(m.maxHiddenProperty().get()).isEqualTo(20);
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
                new Case("evolution", "hiddenLayers", 21, m -> m.hiddenLayersProperty().set(21)),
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

    private static ConstraintConfig.Polygon polygon(SetupViewModel m) {
        return (ConstraintConfig.Polygon) m.config().orElseThrow().constraint();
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
