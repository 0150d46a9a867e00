package org.evojoint.report;

import java.util.List;
import java.util.Optional;

/**
 * The figures the paper (Jenkins and Angel) prints in its Tables II and III, quoted exactly as printed, in one
 * place. Each value keeps its printed text (what the report shows) beside its number; a figure the paper does not
 * give is {@link #NOT_GIVEN}. The figures of Figs. 3, 4, 5 and 9 to 11 are not in the paper's text (the figures are
 * images), so the report draws no paper values in them.
 */
public final class PaperValues {

    /** What the report shows where the paper gives no figure. */
    public static final String NOT_GIVEN = "not given";

    private PaperValues() {
    }

    /**
     * One row of Table III, "Comparative performance on test data": {@code Min / Max Error}, {@code Avg. Error},
     * {@code Avg. Hidden Nodes}, {@code Avg. Pythag. Error}. The paper gives no minimum or maximum of the hidden
     * nodes or the Pythagorean error and no 4-D distance.
     *
     * @param name       "Regular" or "Irregular", as the table labels the row
     * @param minMse     the printed minimum test MSE
     * @param maxMse     the printed maximum
     * @param avgMse     the printed average
     * @param avgHidden  the printed average number of hidden nodes
     * @param avgPythag  the printed average Pythagorean error
     */
    public record TableThreeRow(String name, String minMse, String maxMse, String avgMse, String avgHidden,
                                String avgPythag) {
    }

    /** Table III's regular (cone) row. */
    public static final TableThreeRow TABLE3_REGULAR =
            new TableThreeRow("Regular", "4.79E-05", "7.86E-04", "3.31E-04", "16", "0.0197");
    /**
     * Table III's irregular row. Its minimum, 9.41E-03, is printed larger than its maximum and its average; it is
     * quoted as printed.
     */
    public static final TableThreeRow TABLE3_IRREGULAR =
            new TableThreeRow("Irregular", "9.41E-03", "1.41E-03", "1.24E-03", "18.4", "0.0430");

    /**
     * One row of Table II, "Effect of eigenvalue variance on MSE".
     *
     * @param alignment the "Limb Start Alignment": X, Y or Z
     * @param variance  the printed "Variance of Eigenvector Contributions"
     * @param avgMse    the printed "Average MSE"
     * @param avgPythag the printed "Average Pythagorean Error"
     */
    public record TableTwoRow(String alignment, String variance, String avgMse, String avgPythag) {
    }

    /** Table II's rows, in the paper's order (Y, Z, X). */
    public static final List<TableTwoRow> TABLE2 = List.of(
            new TableTwoRow("Y", "310.9959", "5.61E-04", "0.023673"),
            new TableTwoRow("Z", "311.4465", "4.60E-04", "0.02448747"),
            new TableTwoRow("X", "317.2301", "4.88E-04", "0.0257511"));

    /** Table II's row for the alignment {@code axis} ({@code "X"}, {@code "Y"} or {@code "Z"}, any case). */
    public static Optional<TableTwoRow> tableTwo(String axis) {
        return TABLE2.stream().filter(r -> r.alignment().equalsIgnoreCase(axis)).findFirst();
    }
}
