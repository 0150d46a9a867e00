package org.evojoint.family;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;

import org.junit.jupiter.api.Test;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Json;
import org.evojoint.quaternion.Vec3;

/** Reading family specs strictly, their rules, and the default family as it is drawn on every machine. */
class FamilySpecTest {

    @Test
    void anEmptySpecIsTheDefaultAndASpecReadsBackFromItsJson() {
        assertThat(FamilyReader.parse("{}")).isEqualTo(FamilySpec.DEFAULT);
        FamilySpec s = FamilyReader.parse("{\"seed\": 9, \"polygons\": 3, \"vertices\": [4, 7], \"boundaryDeg\":"
                + " [20, 80], \"convexShare\": 0.25, \"minGapDeg\": 12, \"cones\": 2, \"coneRadiusDeg\": [30, 60],"
                + " \"alignments\": [\"oblique\", \"X\"], \"offCenterShare\": 1, \"offCenter\": [0.1, 0.2]}");
        assertThat(s.seed()).isEqualTo(9);
        assertThat(s.minVertices()).isEqualTo(4);
        assertThat(s.maxConeDeg()).isEqualTo(60);
        assertThat(s.alignments()).containsExactly(FamilySpec.Alignment.OBLIQUE, FamilySpec.Alignment.X);
        assertThat(FamilyReader.parse(Json.write(s.toJson()))).isEqualTo(s);
        assertThat(FamilyReader.parse(Json.write(FamilySpec.DEFAULT.toJson()))).isEqualTo(FamilySpec.DEFAULT);
        assertThat(s.withSeed(3).seed()).isEqualTo(3);
        assertThat(s.withSeed(3).withSeed(9)).isEqualTo(s);
    }

    @Test
    void badSpecsAreRefusedNamingTheKey() {
        List<String[]> cases = List.of(
                new String[] {"{\"polygons\": -1}", "polygons: must be an integer in [0, 999], got -1"},
                new String[] {"{\"cones\": 1000}", "cones: must be an integer in [0, 999], got 1000"},
                new String[] {"{\"polygons\": 0, \"cones\": 0}", "polygons: a family needs at least one joint"},
                new String[] {"{\"vertices\": [6, 5]}", "vertices: must be [min, max] with 3 <= min <= max <= 64"},
                new String[] {"{\"vertices\": [3, 5]}", "vertices: a concave polygon needs at least 4 vertices"},
                new String[] {"{\"vertices\": [5, 65]}", "vertices: must be [min, max] with 3 <= min <= max <= 64"},
                new String[] {"{\"vertices\": [5, 5.5]}", "vertices[1]: must be an integer"},
                new String[] {"{\"vertices\": 5}", "vertices: must be an array"},
                new String[] {"{\"boundaryDeg\": [-1, 90]}", "boundaryDeg: must be [min, max] degrees with 0 < min"},
                new String[] {"{\"boundaryDeg\": [60, 50]}", "boundaryDeg: must be [min, max] degrees with 0 < min"},
                new String[] {"{\"boundaryDeg\": [85, 100]}", "boundaryDeg: convex polygons lie within 85 degrees"},
                new String[] {"{\"coneRadiusDeg\": [10, 180]}", "coneRadiusDeg: must be [min, max] degrees"},
                new String[] {"{\"convexShare\": 1.5}", "convexShare: must be in [0, 1], got 1.5"},
                new String[] {"{\"offCenterShare\": -0.1}", "offCenterShare: must be in [0, 1], got -0.1"},
                new String[] {"{\"minGapDeg\": 0}", "minGapDeg: must be in (0, 180), got 0.0"},
                new String[] {"{\"minGapDeg\": 25}", "minGapDeg: 16 vertices at least 25.0 degrees apart do not fit"},
                new String[] {"{\"offCenter\": [0.5, 1]}", "offCenter: must be [min, max] with 0 <= min <= max < 1"},
                new String[] {"{\"alignments\": []}", "alignments: must list at least one alignment"},
                new String[] {"{\"alignments\": [\"X\", \"X\"]}", "alignments: lists an alignment twice: [X, X]"},
                new String[] {"{\"alignments\": [\"W\"]}", "alignments[0]: must be one of"},
                new String[] {"{\"seeds\": 1}", "seeds: unknown key (allowed here: seed, polygons, vertices,"},
                new String[] {"[]", "a family spec must be a JSON object"});
        for (String[] c : cases) {
            assertThatThrownBy(() -> FamilyReader.parse(c[0])).as(c[0]).isInstanceOf(InvalidValueException.class)
                    .hasMessageStartingWith(c[1]);
        }
        // without polygons, polygon rules do not apply
        assertThat(FamilyReader.parse("{\"polygons\": 0, \"vertices\": [3, 3], \"boundaryDeg\": [90, 100]}").cones())
                .isEqualTo(5);
    }

    @Test
    void aSpecTheGeneratorCannotMeetIsRefusedInOneLine() {
        FamilySpec tight = FamilyReader.parse("{\"cones\": 0, \"polygons\": 1, \"vertices\": [5, 5],"
                + " \"convexShare\": 0, \"boundaryDeg\": [20, 20.01]}");
        assertThatThrownBy(() -> FamilyGenerator.generate(tight)).isInstanceOf(InvalidValueException.class)
                .hasMessage("polygon 1: no concave polygon of 5 vertices at least 10 degrees apart with its boundary"
                        + " 20 to 20.01 degrees from its centre in 10000 draws; widen boundaryDeg or lower minGapDeg");
    }

    /**
     * The default family, pinned: a different JVM, platform or a change of the generator that drew other joints
     * would fail here (the sweep directories of earlier runs record their joints, so they are not affected).
     */
    @Test
    void theDefaultFamilyIsTheSameOnEveryMachine() {
        Family f = FamilyGenerator.generate(FamilySpec.DEFAULT);
        assertThat(f.joints()).extracting(FamilyJoint::name).containsExactly("p01-concave-13v-Z-off",
                "p02-convex-13v-X-off", "p03-concave-10v-X", "p04-convex-5v-Z-off", "p05-convex-6v-Y",
                "p06-convex-5v-Z", "p07-concave-11v-Y", "p08-convex-12v-Y", "p09-convex-9v-Z-off",
                "p10-convex-5v-Z-off", "p11-concave-13v-Y", "p12-concave-6v-oblique", "p13-concave-9v-oblique",
                "p14-concave-12v-Y-off", "p15-concave-10v-oblique-off", "p16-concave-12v-oblique-off",
                "p17-convex-6v-X", "p18-convex-14v-X", "p19-concave-8v-X-off", "p20-convex-10v-oblique-off",
                "c01-cone-10-X", "c02-cone-45-oblique-off", "c03-cone-80-Y", "c04-cone-115-Z-off",
                "c05-cone-150-X-off");
        ConstraintConfig.Polygon p05 = (ConstraintConfig.Polygon) f.joints().get(4).constraint();
        assertThat(p05.vertices().get(0)).isEqualTo(new Vec3(0.5484562975094404, 0.621207743439026,
                0.559729067686885));
        assertThat(p05.center()).isEqualTo(Vec3.Y);
    }
}
