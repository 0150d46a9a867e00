package org.evojoint.sweep;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.InputMode;
import org.evojoint.family.Family;
import org.evojoint.family.FamilyGenerator;
import org.evojoint.family.FamilyJoint;
import org.evojoint.family.FamilyReader;
import org.evojoint.family.FamilySpec;
import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Json;
import org.evojoint.quaternion.Vec3;
import org.evojoint.testing.Samples;

/** Co-varied keys, labels and family entries of a sweep: expansion, the index, sweep.json, and refusals. */
class SweepCoVaryTest {

    private static final String SMALL_FAMILY = "{\"polygons\": 2, \"vertices\": [5, 6], \"cones\": 1, \"seed\": 4}";

    private static SweepSpec parse(String vary, String extra) {
        return SweepReader.parse("{\"format\": \"evojoint-sweep\", \"version\": 1, \"base\": {\"constraint\":"
                + " {\"type\": \"cone\", \"radiusDeg\": 20}}, \"vary\": " + vary + extra + "}", null);
    }

    @Test
    void coVariedKeysAreSetTogetherAndKeepTheNestedOrder() {
        Sweep s = Sweep.of(parse("[{\"keys\": [\"limb.axis\", \"constraint.center\"], \"values\": [[\"X\", \"X\"],"
                + " [\"Z\", [0, 1, 1]]]}, {\"key\": \"constraint.radiusDeg\", \"values\": [10, 30, 50]}]",
                ", \"repeats\": 2"));
        assertThat(s.spec().combinations()).isEqualTo(6);
        assertThat(s.spec().keys()).containsExactly("limb.axis", "constraint.center", "constraint.radiusDeg");
        SweepCell c = s.cells().get(9); // combination 4: the second tuple, radius 30; repeat 2
        assertThat(c.combination()).isEqualTo(4);
        assertThat(c.config().limbAxis()).isEqualTo(Vec3.Z);
        ConstraintConfig.Cone cone = (ConstraintConfig.Cone) c.config().constraint();
        assertThat(cone.center().angleTo(new Vec3(0, 1, 1))).isLessThan(1e-15);
        assertThat(cone.radiusDeg()).isEqualTo(30);
        assertThat(s.describe(c)).isEqualTo("limb.axis=\"Z\", constraint.center=[0,1,1], constraint.radiusDeg=30");
        assertThat(Sweep.of(SweepReader.parse(s.json(), null)).json()).isEqualTo(s.json());
        assertThat(s.json()).contains("\"keys\" : [ \"limb.axis\", \"constraint.center\" ]");
    }

    @Test
    void labelledValuesAreShownByTheirLabels(@TempDir Path dir) throws Exception {
        Sweep s = Sweep.of(parse("[{\"keys\": [\"limb.axis\", \"constraint\"], \"name\": \"row\", \"labels\":"
                + " [\"regular\", \"wide\"], \"values\": [[\"Y\", {\"type\": \"cone\", \"radiusDeg\": 20}],"
                + " [\"X\", {\"type\": \"cone\", \"radiusDeg\": 60}]]}]", ", \"repeats\": 1"));
        assertThat(s.cells()).extracting(s::describe).containsExactly("row=regular", "row=wide");
        assertThat(s.cells().get(1).labels()).containsExactly("wide");
        SweepIndex.write(s, dir);
        List<String> csv = Files.readAllLines(dir.resolve(SweepIndex.CSV));
        assertThat(csv.get(0)).isEqualTo("id,index,combination,repeat,row,limb.axis,constraint,datasetSeed,"
                + "evolutionSeed,dir,status");
        assertThat(csv.get(2)).startsWith("0001,1,1,1,wide,\"\"\"X\"\"\",\"{\"\"type\"\":\"\"cone\"\",");
        JsonNode index = Json.readTree(dir.resolve(SweepIndex.JSON));
        assertThat(index.get("keys").toString()).isEqualTo("[\"limb.axis\",\"constraint\"]");
        assertThat(index.get("labels").toString()).isEqualTo("[\"row\"]");
        JsonNode cell = index.get("cells").get(1);
        assertThat(cell.get("labels").get("row").asText()).isEqualTo("wide");
        assertThat(cell.get("values").get("constraint").get("radiusDeg").asInt()).isEqualTo(60);
        // labels given without a name are called "label"
        assertThat(Sweep.of(parse("[{\"key\": \"limb.axis\", \"labels\": [\"x\"], \"values\": [\"X\"]}]",
                ", \"repeats\": 1")).describe(Sweep.of(parse("[{\"key\": \"limb.axis\", \"labels\": [\"x\"],"
                + " \"values\": [\"X\"]}]", ", \"repeats\": 1")).cells().get(0))).isEqualTo("label=x");
    }

    @Test
    void aSweepWithoutLabelsHasNoLabelFields(@TempDir Path dir) throws Exception {
        Sweep s = Sweep.of(parse("[{\"key\": \"constraint.radiusDeg\", \"values\": [10]}]", ", \"repeats\": 1"));
        SweepIndex.write(s, dir);
        assertThat(Files.readString(dir.resolve(SweepIndex.JSON))).doesNotContain("labels");
        assertThat(Files.readAllLines(dir.resolve(SweepIndex.CSV)).get(0))
                .isEqualTo("id,index,combination,repeat,constraint.radiusDeg,datasetSeed,evolutionSeed,dir,status");
    }

    @Test
    void aFamilyExpandsToItsJointsNamedByThem() {
        Sweep s = Sweep.of(parse("[{\"family\": " + SMALL_FAMILY + "}, {\"key\": \"dataset.target\", \"values\":"
                + " [\"correction\", \"corrected\"]}]", ", \"repeats\": 1"));
        Family f = FamilyGenerator.generate(FamilyReader.parse(SMALL_FAMILY));
        assertThat(s.cells()).hasSize(6);
        assertThat(s.spec().keys()).containsExactly("limb", "constraint", "dataset.target");
        for (int j = 0; j < 3; j++) {
            FamilyJoint joint = f.joints().get(j);
            SweepCell c = s.cells().get(2 * j + 1);
            assertThat(s.describe(c)).isEqualTo("joint=" + joint.name() + ", dataset.target=\"corrected\"");
            assertThat(c.config().constraint().withUnitDirections())
                    .isEqualTo(joint.constraint().withUnitDirections());
            assertThat(c.config().limbAxis()).isEqualTo(joint.limbAxis().normalize());
        }
        assertThat(s.describe(s.cells().get(0))).startsWith("joint=p01-");
    }

    @Test
    void sweepJsonRecordsTheExpandedValuesAndReadsBackToThemNotToTheGenerator() throws Exception {
        Sweep s = Sweep.of(parse("[{\"family\": " + SMALL_FAMILY + "}]", ", \"repeats\": 1"));
        JsonNode entry = Json.parse(s.json()).get("vary").get(0);
        assertThat(entry.get("keys").toString()).isEqualTo("[\"limb\",\"constraint\"]");
        assertThat(entry.get("name").asText()).isEqualTo("joint");
        assertThat(entry.get("family").get("seed").asLong()).isEqualTo(4);
        assertThat(entry.get("family").get("minGapDeg").asDouble()).isEqualTo(10); // the spec spelled out
        assertThat(entry.get("labels")).hasSize(3);
        assertThat(entry.get("values")).hasSize(3);
        assertThat(Sweep.of(SweepReader.parse(s.json(), null)).json()).isEqualTo(s.json());
        // a generator that drew other joints later would not change what the directory's sweep.json holds
        String otherSeed = s.json().replace("\"seed\" : 4", "\"seed\" : 5");
        Sweep recorded = Sweep.of(SweepReader.parse(otherSeed, null));
        assertThat(recorded.cells()).extracting(c -> c.config().constraint())
                .isEqualTo(s.cells().stream().map(c -> c.config().constraint()).toList());
    }

    @Test
    void jointsChooseASubsetOfTheFamilyInTheFamilysOrder() throws Exception {
        Family f = FamilyGenerator.generate(FamilyReader.parse(SMALL_FAMILY));
        String first = f.joints().get(0).name(), cone = f.joints().get(2).name();
        Sweep s = Sweep.of(parse("[{\"family\": " + SMALL_FAMILY + ", \"joints\": [\"" + cone + "\", \"" + first
                + "\"]}]", ", \"repeats\": 1"));
        assertThat(s.cells().stream().map(s::describe).toList()).containsExactly("joint=" + first, "joint=" + cone);
        assertThat(s.cells().get(1).config().constraint().withUnitDirections())
                .isEqualTo(f.joints().get(2).constraint().withUnitDirections());
        JsonNode entry = Json.parse(s.json()).get("vary").get(0);
        assertThat(entry.has("joints")).isFalse(); // the labels record the choice
        assertThat(entry.get("labels").toString()).isEqualTo("[\"" + first + "\",\"" + cone + "\"]");
        assertThat(Sweep.of(SweepReader.parse(s.json(), null)).json()).isEqualTo(s.json());
        List<String[]> cases = List.of(
                new String[] {"[{\"family\": " + SMALL_FAMILY + ", \"joints\": [\"p09\"]}]",
                    "vary[0].joints[0]: \"p09\" is not a joint of this family (its joints are " + first + " to "},
                new String[] {"[{\"family\": " + SMALL_FAMILY + ", \"joints\": [\"" + first + "\", \"" + first
                    + "\"]}]", "vary[0].joints[1]: \"" + first + "\" is named twice"},
                new String[] {"[{\"family\": " + SMALL_FAMILY + ", \"joints\": []}]",
                    "vary[0].joints: must name at least one joint of the family"},
                new String[] {"[{\"family\": " + SMALL_FAMILY + ", \"joints\": [\"" + first + "\"], \"labels\":"
                    + " [\"a\"], \"values\": [[{}, " + "{\"type\": \"cone\", \"radiusDeg\": 20}]]}]",
                    "vary[0].joints: selects joints of a generated family; an entry that lists its values"});
        for (String[] c : cases) {
            assertThatThrownBy(() -> parse(c[0], ", \"repeats\": 1")).as(c[0])
                    .isInstanceOf(InvalidValueException.class).hasMessageStartingWith(c[1]);
        }
    }

    @Test
    void badEntriesAreRefusedNamingTheKey() {
        String cone = "{\"type\": \"cone\", \"radiusDeg\": 20}";
        List<String[]> cases = List.of(
                new String[] {"[{\"keys\": [\"limb\"], \"values\": [[\"X\"]]}]",
                    "vary[0].keys: must list at least two keys set together (give key for one), got 1"},
                new String[] {"[{\"key\": \"limb\", \"keys\": [\"a\", \"b\"], \"values\": [1]}]",
                    "vary[0].keys: give key (one key) or keys (several set together), not both"},
                new String[] {"[{\"keys\": [\"limb.axis\", \"constraint\"], \"values\": [[\"X\"]]}]",
                    "vary[0].values[0]: must be a list of 2 values, one for each of keys, got 1"},
                new String[] {"[{\"keys\": [\"limb.axis\", \"constraint\"], \"values\": [\"X\"]}]",
                    "vary[0].values[0]: must be a list of 2 values, one for each of keys, got the string \"X\""},
                new String[] {"[{\"keys\": [\"limb\", \"limb.axis\"], \"values\": [[{}, \"X\"]]}]",
                    "vary[0].keys[1]: \"limb.axis\" overlaps this entry's \"limb\"; vary a key or the object"},
                new String[] {"[{\"key\": \"limb.axis\", \"labels\": [\"a\", \"b\"], \"values\": [\"X\"]}]",
                    "vary[0].labels: must give one label for each of the 1 values, got 2"},
                new String[] {"[{\"key\": \"limb.axis\", \"labels\": [\"a\", \"a\"], \"values\": [\"X\", \"Y\"]}]",
                    "vary[0].labels[1]: \"a\" is used twice; labels name values"},
                new String[] {"[{\"key\": \"limb.axis\", \"name\": \"axis\", \"values\": [\"X\"]}]",
                    "vary[0].name: names the labels, so it needs labels"},
                new String[] {"[{\"key\": \"limb.axis\", \"name\": \"status\", \"labels\": [\"x\"], \"values\":"
                    + " [\"X\"]}]", "vary[0].name: \"status\" is already a column of the index"},
                new String[] {"[{\"key\": \"limb.axis\", \"name\": \"a b\", \"labels\": [\"x\"], \"values\":"
                    + " [\"X\"]}]", "vary[0].name: must be a word such as joint"},
                new String[] {"[{\"key\": \"limb.axis\", \"values\": [\"X\"], \"family\": {}}]",
                    "vary[0].key: unknown key (allowed here: keys, name, family, joints, labels, values)"},
                new String[] {"[{\"keys\": [\"constraint\", \"limb\"], \"family\": {}}]",
                    "vary[0].keys: a family sets limb and constraint together: must be [\"limb\", \"constraint\"]"},
                new String[] {"[{\"family\": {}, \"labels\": [\"a\"]}]",
                    "vary[0].labels: are the joints' names when the family is generated; give values with them"},
                new String[] {"[{\"family\": {\"vertices\": [2, 5]}}]",
                    "vary[0].family.vertices: must be [min, max] with 3 <= min <= max <= 64, got [2, 5]"},
                new String[] {"[{\"family\": {\"polygns\": 3}}]", "vary[0].family.polygns: unknown key"},
                new String[] {"[{\"family\": {\"cones\": 0, \"vertices\": [5, 5], \"boundaryDeg\": [20, 20.01]}}]",
                    "vary[0].family: polygon 1: no "},
                new String[] {"[{\"key\": \"limb.axis\", \"values\": [\"X\"]}, {\"keys\": [\"a\", \"limb\"],"
                    + " \"values\": [[1, " + cone + "]]}]",
                    "vary[1].keys[1]: \"limb\" overlaps vary[0]'s \"limb.axis\""});
        for (String[] c : cases) {
            assertThatThrownBy(() -> parse(c[0], ", \"repeats\": 1")).as(c[0])
                    .isInstanceOf(InvalidValueException.class).hasMessageStartingWith(c[1]);
        }
    }

    @Test
    void theFamilySampleSweepsAreTheDefaultFamilyWithTheRegularSamplesSettings() {
        // family-direction.json: the defaults; family.json: the same fed the swing, the default before stage four
        familySweep("sweeps/family-direction.json", null);
        familySweep("sweeps/family.json", InputMode.SWING);
    }

    private static void familySweep(String file, InputMode inputMode) {
        Sweep s = Sweep.of(SweepReader.read(Samples.dir().resolve(file)));
        Family f = FamilyGenerator.generate(FamilySpec.DEFAULT);
        assertThat(FamilyReader.read(Samples.dir().resolve("families/default.json"))).isEqualTo(FamilySpec.DEFAULT);
        assertThat(s.cells()).hasSize(25 * 5);
        assertThat(s.cells().stream().map(s::describe).distinct().toList())
                .isEqualTo(f.joints().stream().map(j -> "joint=" + j.name()).toList());
        assertThat(s.describe(s.cells().get(0))).isEqualTo("joint=" + f.joints().get(0).name());
        assertThat(s.cells().get(124).config().constraint()).isInstanceOf(ConstraintConfig.Cone.class);
        RunConfig regular = ConfigReader.read(Samples.dir().resolve("regular-cone-20.json"));
        for (SweepCell c : s.cells()) {
            assertThat(c.config().evolution().toBuilder().seed(regular.evolution().seed()).build())
                    .isEqualTo(regular.evolution());
            assertThat(c.config().training()).isEqualTo(regular.training());
            assertThat(c.config().dataset().toBuilder().seed(regular.dataset().seed()).build())
                    .isEqualTo(inputMode == null ? regular.dataset()
                            : regular.dataset().toBuilder().inputMode(inputMode).build());
        }
    }

    @Test
    void aBoundaryShareAblationComparesItsLevelsOnTheSameValidationAndTestSplits() {
        Sweep s = Sweep.of(parse("[{\"keys\": [\"dataset.boundaryShare\", \"dataset.boundaryBandDeg\"], \"values\":"
                + " [[null, null], [0.3, 5], [0.6, 5]]}, {\"key\": \"dataset.train\", \"values\": [200]}]",
                ", \"repeats\": 2"));
        assertThat(s.cells()).hasSize(6);
        assertThat(s.cells().get(0).config().dataset().boundaryFocus()).isEmpty();
        assertThat(s.cells().get(3).config().dataset().boundaryFocus()).contains(new BoundaryFocus(0.3, 5));
        assertThat(s.describe(s.cells().get(5)))
                .isEqualTo("dataset.boundaryShare=0.6, dataset.boundaryBandDeg=5, dataset.train=200");
        for (int repeat = 0; repeat < 2; repeat++) {
            RunConfig natural = s.cells().get(repeat).config();
            Dataset base = DatasetGenerator.generate(natural.joint(), natural.dataset());
            for (int level = 1; level < 3; level++) {
                RunConfig c = s.cells().get(2 * level + repeat).config();
                BoundaryFocus f = c.dataset().boundaryFocus().orElseThrow();
                Dataset d = DatasetGenerator.generate(c.joint(), c.dataset());
                assertThat(f.countNear(c.joint(), d.train())).isEqualTo(f.nearCount(200));
                assertThat(d.validation()).as("level %d, repeat %d", level, repeat).isEqualTo(base.validation());
                assertThat(d.test()).as("level %d, repeat %d", level, repeat).isEqualTo(base.test());
            }
        }
        assertThat(Sweep.of(SweepReader.parse(s.json(), null)).json()).isEqualTo(s.json());

        SweepSpec bandOnly = parse("[{\"key\": \"dataset.boundaryBandDeg\", \"values\": [5]}]", ", \"repeats\": 1");
        assertThatThrownBy(() -> Sweep.of(bandOnly)).isInstanceOf(InvalidValueException.class).hasMessage(
                "cell 0000 (dataset.boundaryBandDeg=5): dataset.boundaryBandDeg: needs dataset.boundaryShare: the band"
                        + " is where the training split's share of patterns near the boundary is counted");
    }
}
