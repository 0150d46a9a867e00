/**
 * Correcting orientations with a trained network and comparing the result with the exact correction: one
 * orientation at a time through the query evaluator ({@link org.evojoint.correction.NetworkCorrector#compare(
 * org.evojoint.quaternion.Quaternion)}), many at once through the batch kernel
 * ({@link org.evojoint.correction.NetworkCorrector#correct(double[][], int, double[][])}), and whole files of any
 * size in constant memory ({@link org.evojoint.correction.BatchCorrection}). Both paths give the same numbers bit
 * for bit; both honour the net's input mode ({@link org.evojoint.dataset.InputMode}).
 */
package org.evojoint.correction;
