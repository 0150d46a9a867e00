package org.evojoint.gui.genome;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.geometry.Point2D;
import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.scene.control.Label;
import javafx.scene.image.WritableImage;
import javafx.scene.paint.Color;
import javafx.stage.Stage;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.fx.PngSnapshots;
import org.evojoint.gui.fx.SampleFiles;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.gui.workspace.Workspace;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/** The network view headless: an evolved member's nodes in their colours, links by sign, a net from a file. */
@ExtendWith(ApplicationExtension.class)
class NetworkGraphPaneTest {

    private Workspace workspace;
    private NetworkGraphPane pane;

    @Start
    void start(Stage stage) {
        workspace = new Workspace(UiThread.sameThread(), Background.inline());
        pane = new NetworkGraphPane(workspace);
        stage.setScene(new Scene((Parent) pane.node(), 1000, 640));
        stage.show();
    }

    @Test
    void anEvolvedMembersNodesAndStrongestLinkAreDrawn(FxRobot robot) {
        robot.interact(() -> workspace.memberProperty().set(Evolved.best()));
        WaitForAsyncUtils.waitForFxEvents();
        NetworkGraph g = pane.model().graphProperty().get();
        WritableImage[] shot = snapshot(robot);
        PngSnapshots.save(shot[1], "network-graph");

        for (NetworkGraph.GraphNode n : g.nodes()) {
            Point2D p = pane.canvas().position(n);
            Color expected = n.activation() == null ? GridColors.INPUT
                    : GridColors.activation(NodeLabels.activationIndex(n.activation()));
            assertThat(pixel(shot[0], p)).as(n.label()).isEqualTo(expected);
        }
        NetworkGraph.GraphLink strongest = g.linksByStrength().get(g.links().size() - 1);
        Point2D a = pane.canvas().position(g.nodes().get(strongest.from()));
        Point2D b = pane.canvas().position(g.nodes().get(strongest.to()));
        Color mid = pixel(shot[0], a.midpoint(b));
        if (g.nodes().get(strongest.from()).column() != g.nodes().get(strongest.to()).column()) {
            assertThat(strongest.weight() < 0 ? mid.getRed() > mid.getBlue() : mid.getBlue() > mid.getRed())
                    .as("link %s -> %s of weight %f drawn as %s", strongest.from(), strongest.to(), strongest.weight(), mid)
                    .isTrue();
        }
        assertThat(robot.lookup("#graph-title").queryAs(Label.class).getText()).startsWith("Network of generation 0");
    }

    @Test
    void aNetOpenedFromJsonIsShownAndHoveringANodeDescribesIt(FxRobot robot) {
        NetFile file = NetFile.read(SampleFiles.file("nets/irregular-shoulder.net.json"));
        robot.interact(() -> workspace.netProperty().set(new ShownNet(file, "irregular-shoulder.net.json", null)));
        WaitForAsyncUtils.waitForFxEvents();
        NetworkGraph g = pane.model().graphProperty().get();
        PngSnapshots.save(snapshot(robot)[1], "network-graph-net-file");

        NetworkGraph.GraphNode out = g.nodes().get(g.nodes().size() - 1);
        Point2D p = pane.canvas().position(out);
        robot.moveTo(pane.canvas().canvas().localToScreen(p.getX(), p.getY()));
        WaitForAsyncUtils.waitForFxEvents();

        assertThat(robot.lookup("#graph-status").queryAs(Label.class).getText()).startsWith("oz: output ");
    }

    private WritableImage[] snapshot(FxRobot robot) {
        WritableImage[] shot = new WritableImage[2];
        robot.interact(() -> {
            shot[0] = pane.canvas().canvas().snapshot(null, null);
            shot[1] = pane.node().snapshot(null, null);
        });
        return shot;
    }

    private static Color pixel(WritableImage image, Point2D p) {
        return image.getPixelReader().getColor((int) Math.round(p.getX()), (int) Math.round(p.getY()));
    }
}
