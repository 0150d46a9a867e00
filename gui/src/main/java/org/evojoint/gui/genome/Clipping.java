package org.evojoint.gui.genome;

import javafx.scene.layout.Region;
import javafx.scene.shape.Rectangle;

/** Lets a view shrink below its content's natural size, clipped to its bounds (in a split pane, beside another view). */
final class Clipping {

    private Clipping() {
    }

    static void clipToBounds(Region region) {
        region.setMinSize(0, 0);
        Rectangle clip = new Rectangle();
        clip.widthProperty().bind(region.widthProperty());
        clip.heightProperty().bind(region.heightProperty());
        region.setClip(clip);
    }
}
