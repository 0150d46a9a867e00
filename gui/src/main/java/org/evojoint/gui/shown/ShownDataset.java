package org.evojoint.gui.shown;

import java.util.Objects;

import org.evojoint.constraint.Joint;
import org.evojoint.dataset.Dataset;

/**
 * The dataset the views show (3D patterns, PCA, counts) with the joint it was made for.
 *
 * @param dataset its train, validation and test splits
 * @param joint   the limb and constraint whose patterns they are
 * @param label   where it comes from ("regular-cone-20.json", "runs/x/dataset.csv")
 */
public record ShownDataset(Dataset dataset, Joint joint, String label) {

    public ShownDataset {
        Objects.requireNonNull(dataset, "dataset");
        Objects.requireNonNull(joint, "joint");
        Objects.requireNonNull(label, "label");
    }
}
