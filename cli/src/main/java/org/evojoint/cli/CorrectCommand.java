package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.evojoint.constraint.Joint;
import org.evojoint.io.Json;
import org.evojoint.io.NetFile;
import org.evojoint.quaternion.Quaternion;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code evojoint correct NET.json W X Y Z}: one orientation corrected by the network and exactly.
 *
 * <p>Negative components such as {@code -0.5} are positional values, not options: picocli reads an argument that
 * parses as a number as a value, unless the command has an option of that name (this one has none).
 */
@Command(name = "correct", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Correct one orientation (w, x, y, z) with a network file and exactly, and compare them: the"
                + " angle between the two corrected orientations, the limb endpoint distance, the input's validity"
                + " and the network's classification. Negative components are values, not options, for example:",
            "  evojoint correct net.json 0.5 -0.5 0.5 -0.5"})
final class CorrectCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "NET.json", description = "Network file (see docs/net-format.md).")
    Path net;

    @Parameters(index = "1", paramLabel = "W", description = "Real part of the orientation.")
    double w;

    @Parameters(index = "2", paramLabel = "X", description = "Vector part, x.")
    double x;

    @Parameters(index = "3", paramLabel = "Y", description = "Vector part, y.")
    double y;

    @Parameters(index = "4", paramLabel = "Z", description = "Vector part, z.")
    double z;

    @Option(names = {"--normalize", "--normalise"},
            description = "Normalise a quaternion that is not of unit length instead of refusing it.")
    boolean normalize;

    @Option(names = "--json", description = "Print the result as JSON.")
    boolean json;

    @Override
    public Integer call() {
        Quaternion given = new Quaternion(w, x, y, z);
        Quaternion q = orientation(given);
        NetFile nf = NetFile.read(net);
        CorrectionComparison c = CorrectionComparison.of(nf, q);
        PrintWriter out = spec.commandLine().getOut();
        if (json) {
            out.print(Json.write(CorrectReport.json(c, given)));
        } else {
            CorrectReport.print(out, "correction of " + given + " by " + net, nf, c, given);
        }
        return ExitCodes.OK;
    }

    /** The unit orientation to correct; a quaternion off unit length is refused unless --normalize is given. */
    private Quaternion orientation(Quaternion given) {
        if (!given.isFinite()) {
            throw new CliException(ExitCodes.USAGE, "W, X, Y and Z must be finite numbers, got " + given);
        }
        if (given.norm() == 0) {
            throw new CliException(ExitCodes.BAD_INPUT, "the quaternion " + given + " is zero, which is no rotation");
        }
        if (!normalize && !given.isUnit(Joint.UNIT_TOLERANCE)) {
            throw new CliException(ExitCodes.BAD_INPUT, "the quaternion " + given + " is not of unit length (norm "
                    + given.norm() + "); pass --normalize to normalise it");
        }
        // also within the tolerance: the network and the exact correction then see the same unit quaternion
        return given.normalize();
    }
}
