package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import org.evojoint.family.Family;
import org.evojoint.family.FamilyGenerator;
import org.evojoint.family.FamilyJoint;
import org.evojoint.family.FamilyReader;
import org.evojoint.family.FamilySpec;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.Json;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint family SPEC.json|--default --out FILE.json}: a family of joints, for inspection. */
@Command(name = "family", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Generate a family of joints from a spec (see docs/family.md) into one JSON file (each joint's"
                + " limb and constraint as a configuration holds them, with what was measured of it), and print"
                + " one line per joint. A sweep varies over the same family with {\"family\": SPEC} (docs/sweeps.md).")
final class FamilyCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SPEC.json",
            description = "Family spec (see docs/family.md); absent keys take the default family's values.")
    Path specFile;

    @Option(names = "--default", description = "Generate the default family (samples/families/default.json).")
    boolean useDefault;

    @Option(names = "--seed", paramLabel = "S", description = "Override the spec's seed.")
    Long seed;

    @Option(names = {"-o", "--out"}, required = true, paramLabel = "FILE.json", description = "Output JSON file.")
    Path out;

    @Option(names = {"-f", "--force"}, description = "Replace the output file if it exists.")
    boolean force;

    @Override
    public Integer call() {
        if ((specFile == null) == !useDefault) {
            throw new CliException(ExitCodes.USAGE, specFile == null ? "give a family spec SPEC.json or --default"
                    : "give a family spec SPEC.json or --default, not both");
        }
        FamilySpec fs = useDefault ? FamilySpec.DEFAULT : FamilyReader.read(specFile);
        if (seed != null) {
            fs = fs.withSeed(seed);
        }
        Outputs.checkFile(out, force);
        Family family = FamilyGenerator.generate(fs);
        AtomicFiles.writeString(out, Json.write(family.toJson()));
        print(spec.commandLine().getOut(), family);
        return ExitCodes.OK;
    }

    private void print(PrintWriter w, Family family) {
        long convex = family.joints().stream().filter(j -> j.shape() == FamilyJoint.Shape.CONVEX).count();
        long concave = family.joints().stream().filter(j -> j.shape() == FamilyJoint.Shape.CONCAVE).count();
        w.printf(Locale.ROOT, "family of %d joints, seed %d: %d convex and %d concave polygons, %d cones%n",
                family.joints().size(), family.spec().seed(), convex, concave,
                family.joints().size() - convex - concave);
        int width = family.joints().stream().mapToInt(j -> j.name().length()).max().orElse(4);
        w.printf(Locale.ROOT, "  %-" + width + "s %8s %6s %16s %10s %10s%n", "name", "vertices", "reflex",
                "boundary (deg)", "offset", "rest margin");
        for (FamilyJoint j : family.joints()) {
            w.printf(Locale.ROOT, "  %-" + width + "s %8s %6s %7.1f to %5.1f %10.1f %10.1f%n", j.name(),
                    j.vertexCount() == 0 ? "-" : Integer.toString(j.vertexCount()),
                    j.vertexCount() == 0 ? "-" : Integer.toString(j.reflexVertices()), j.nearestDeg(),
                    j.farthestDeg(), j.centerOffsetDeg(), j.restMarginDeg());
        }
        w.println("wrote " + out);
    }
}
