package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import org.evojoint.constraint.Joint;
import org.evojoint.correction.BatchCorrection;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.correction.TrainingDomain;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.QuaternionArrays;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code evojoint correct NET.json W X Y Z}: one orientation corrected by the network and exactly; with
 * {@code --in FILE.csv --out OUT.csv}, every orientation of a file ({@link BatchCorrection}).
 *
 * <p>Negative components such as {@code -0.5} are positional values, not options: picocli reads an argument that
 * parses as a number as a value, unless the command has an option of that name (this one has none).
 */
@Command(name = "correct", mixinStandardHelpOptions = true, sortOptions = false,
        customSynopsis = {"evojoint correct [OPTIONS] NET.json W X Y Z",
            "       evojoint correct [OPTIONS] NET.json --in FILE.csv --out OUT.csv"},
        description = {"Correct one orientation (w, x, y, z) with a network file and exactly, and compare them: the"
                + " angle between the two corrected orientations, the limb endpoint distance, the input's validity"
                + " and the network's classification. Negative components are values, not options, for example:",
            "  evojoint correct net.json 0.5 -0.5 0.5 -0.5",
            "With --in, correct every orientation of a CSV file whose header names columns w,x,y,z (or"
                + " in_w,in_x,in_y,in_z, as in a dataset file; other columns are kept) and write the rows with the"
                + " network-corrected and exact corrected orientations, the angle between them, the endpoint"
                + " distance, the validity and the network's classification appended (prefixed with correct_ when"
                + " the input has a column of the same name). The file is streamed: any size runs in little memory."})
final class CorrectCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "NET.json", description = "Network file (see docs/net-format.md).")
    Path net;

    @Parameters(index = "1", arity = "0..1", paramLabel = "W", description = "Real part of the orientation.")
    Double w;

    @Parameters(index = "2", arity = "0..1", paramLabel = "X", description = "Vector part, x.")
    Double x;

    @Parameters(index = "3", arity = "0..1", paramLabel = "Y", description = "Vector part, y.")
    Double y;

    @Parameters(index = "4", arity = "0..1", paramLabel = "Z", description = "Vector part, z.")
    Double z;

    @Option(names = {"-i", "--in"}, paramLabel = "FILE.csv",
            description = "Correct every orientation of this file instead of one (needs --out).")
    Path in;

    @Option(names = {"-o", "--out"}, paramLabel = "OUT.csv", description = "Where --in writes its rows.")
    Path out;

    @Option(names = {"-f", "--force"}, description = "Replace OUT.csv if it exists.")
    boolean force;

    @Option(names = {"--normalize", "--normalise"},
            description = "Normalise quaternions that are not of unit length instead of refusing them.")
    boolean normalize;

    @Option(names = "--json", description = "Print the result as JSON.")
    boolean json;

    @Override
    public Integer call() {
        int given = (w != null ? 1 : 0) + (x != null ? 1 : 0) + (y != null ? 1 : 0) + (z != null ? 1 : 0);
        if (in != null) {
            if (given > 0) {
                throw new CliException(ExitCodes.USAGE, "give either W X Y Z or --in FILE.csv, not both");
            }
            if (out == null) {
                throw new CliException(ExitCodes.USAGE, "--in needs --out OUT.csv for the corrected rows");
            }
            return batch();
        }
        if (given < 4) {
            throw new CliException(ExitCodes.USAGE, "expected the four components W X Y Z after NET.json, got "
                    + given + " (or --in FILE.csv --out OUT.csv)");
        }
        if (out != null) {
            throw new CliException(ExitCodes.USAGE, "--out writes the rows of --in; one orientation is printed");
        }
        Quaternion q0 = new Quaternion(w, x, y, z);
        Quaternion q = orientation(q0);
        NetFile nf = NetFile.read(net);
        CorrectionComparison c = new NetworkCorrector(nf).compare(q);
        TrainingDomain.Counter domain = TrainingDomain.of(nf).counter(nf.limbAxis());
        domain.add(q.w(), q.x(), q.y(), q.z());
        warn(domain.warning(net.toString()));
        PrintWriter pw = spec.commandLine().getOut();
        if (json) {
            pw.print(Json.write(CorrectReport.json(c, q0, nf)));
        } else {
            CorrectReport.print(pw, "correction of " + q0 + " by " + net, nf, c, q0);
        }
        return ExitCodes.OK;
    }

    private int batch() {
        NetFile nf = NetFile.read(net);
        Outputs.checkFile(out, force);
        BatchCorrection.Summary s = BatchCorrection.run(nf, net.toString(), in, out, normalize);
        warn(s.warning());
        PrintWriter pw = spec.commandLine().getOut();
        if (json) {
            pw.print(Json.write(Json.mapper().valueToTree(s)));
        } else {
            pw.printf(Locale.ROOT, "corrected %d orientations of %s by %s: %d invalid%s%n", s.rows(), in, net,
                    s.invalid(), s.scaled() > 0 ? ", " + s.scaled() + " normalised" : "");
            pw.printf(Locale.ROOT, "network against exact: mean angle %.4f deg, largest %.4f deg, mean endpoint"
                    + " distance %.5f; classified otherwise than valid: %d%n", s.meanAngleDeg(), s.maxAngleDeg(),
                    s.meanDistance(), s.misclassified());
            if (!s.addedColumns().equals(BatchCorrection.ADDED)) {
                pw.println("the input has a column named as an added one, so the added columns are prefixed: "
                        + s.addedColumns());
            }
            pw.println("wrote " + out);
        }
        return ExitCodes.OK;
    }

    private void warn(String warning) {
        if (warning != null) {
            PrintWriter err = spec.commandLine().getErr();
            err.println("evojoint: " + warning);
            err.flush();
        }
    }

    /**
     * The unit orientation to correct; a quaternion off unit length is refused unless --normalize is given. The
     * norm is computed with scaling, so any finite non-zero quaternion (1e-300, or 1e200 components) normalises
     * and messages state its true norm.
     */
    private Quaternion orientation(Quaternion given) {
        if (!given.isFinite()) {
            throw new CliException(ExitCodes.USAGE, "W, X, Y and Z must be finite numbers, got " + given);
        }
        double norm = QuaternionArrays.scaledNorm(given.w(), given.x(), given.y(), given.z());
        if (norm == 0) {
            throw new CliException(ExitCodes.BAD_INPUT, "the quaternion " + given + " is zero, which is no rotation");
        }
        if (!normalize && Math.abs(norm - 1) > Joint.UNIT_TOLERANCE) {
            throw new CliException(ExitCodes.BAD_INPUT, "the quaternion " + given + " is not of unit length (norm "
                    + norm + "); pass --normalize to normalise it");
        }
        // also within the tolerance: the network and the exact correction then see the same unit quaternion
        return given.normalize();
    }
}
