package org.evojoint.gui.limb;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;

import javafx.geometry.Point2D;
import javafx.geometry.Point3D;
import javafx.scene.Scene;
import javafx.scene.SnapshotParameters;
import javafx.scene.image.WritableImage;
import javafx.scene.input.KeyCode;
import javafx.scene.input.MouseButton;
import javafx.scene.paint.Color;
import javafx.stage.Stage;

import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

import org.evojoint.gui.fx.Displays;

/**
 * The 3D limb view renders the regular sample's net and dataset: the boundary's colour along the projected cone
 * circle, the test patterns' colours at their projected endpoints, and the sphere where nothing else is.
 */
@Tag("scene3d")
@ExtendWith(ApplicationExtension.class)
class Limb3DViewTest {

    private Limb3DView view;

    @BeforeAll
    static void display() {
        Displays.assumeDisplay();
    }

    @Start
    void start(Stage stage) {
        Displays.requireScene3d();
        view = new Limb3DView(LimbFixtures.workspace("regular-cone-20", true, true));
        view.model().arcsProperty().set(ArcSelection.NONE);
        stage.setScene(new Scene((javafx.scene.Parent) view.node(), 1000, 640));
        stage.show();
    }

    private WritableImage shot(FxRobot robot) {
        WritableImage[] img = new WritableImage[1];
        robot.interact(() -> img[0] = view.sphere().subScene().snapshot(new SnapshotParameters(), null));
        return img[0];
    }

    /** Where the world point {@code p} lands in the sub-scene's snapshot. */
    private Point2D project(FxRobot robot, Vec3 p) {
        Point2D[] out = new Point2D[1];
        robot.interact(() -> {
            Point2D screen = view.sphere().sphere().localToScreen(new Point3D(p.x(), p.y(), p.z()));
            out[0] = screen.subtract(view.sphere().subScene().localToScreen(0, 0));
        });
        return out[0];
    }

    /** The camera's position in world coordinates: a unit point {@code p} faces it when {@code p . eye > 1}. */
    private Vec3 camera(FxRobot robot) {
        Point3D[] c = new Point3D[1];
        robot.interact(() -> c[0] = view.sphere().subScene().getCamera().localToScene(Point3D.ZERO, false));
        return new Vec3(c[0].getX(), c[0].getY(), c[0].getZ());
    }

    private static double distance(Color a, int rgb) {
        double r = ((rgb >> 16) & 255) / 255.0, g = ((rgb >> 8) & 255) / 255.0, b = (rgb & 255) / 255.0;
        return Math.abs(a.getRed() - r) + Math.abs(a.getGreen() - g) + Math.abs(a.getBlue() - b);
    }

    /** Whether a pixel within {@code radius} of {@code at} has a colour within {@code tolerance} of {@code rgb}. */
    private static boolean near(WritableImage img, Point2D at, int radius, int rgb, double tolerance) {
        for (int dy = -radius; dy <= radius; dy++) {
            for (int dx = -radius; dx <= radius; dx++) {
                int x = (int) Math.round(at.getX()) + dx, y = (int) Math.round(at.getY()) + dy;
                if (x >= 0 && y >= 0 && x < img.getWidth() && y < img.getHeight()
                        && distance(img.getPixelReader().getColor(x, y), rgb) <= tolerance) {
                    return true;
                }
            }
        }
        return false;
    }

    @Test
    void theBoundaryIsDrawnAlongTheConeCircle(FxRobot robot) {
        WritableImage img = shot(robot);
        LimbFixtures.png(img, Path.of("target/screenshots/limb-3d-regular.png"));
        LimbScene s = view.model().sceneProperty().get();
        int hits = 0, tried = 0;
        Vec3 eye = camera(robot);
        for (int i = 0; i < s.boundary().size(); i += 4) {
            if (s.boundary().get(i).dot(eye) < 1.05) {
                continue; // behind the sphere, seen through it: tinted
            }
            tried++;
            hits += near(img, project(robot, s.boundary().get(i)), 2, SceneColors.BOUNDARY, 0.25) ? 1 : 0;
        }
        assertThat(tried).isGreaterThan(5);
        assertThat(hits).as("boundary points found of %d", tried).isGreaterThanOrEqualTo(tried * 9 / 10);
    }

    @Test
    void testPatternsShowTheirErrorColours(FxRobot robot) {
        WritableImage img = shot(robot);
        LimbScene s = view.model().sceneProperty().get();
        int hits = 0, tried = 0;
        Vec3 eye = camera(robot);
        for (int i = 0; i < s.testCount(); i += 10) {
            Vec3 p = s.testEndpoint(i);
            Point2D at = project(robot, p);
            if (p.dot(eye) < 1.2 || at.getX() < 0 || at.getY() < 0 || at.getX() >= img.getWidth()
                    || at.getY() >= img.getHeight()) {
                continue; // patterns behind the sphere are tinted by it, and may hide behind front ones
            }
            tried++;
            int rgb = PatternMeshes.ERROR_PALETTE.rgb(PatternMeshes.colorIndex(s, i, true));
            hits += near(img, at, 2, rgb, 0.2) ? 1 : 0;
        }
        assertThat(tried).isGreaterThan(10);
        assertThat(hits).as("patterns found of %d", tried).isGreaterThanOrEqualTo(tried * 8 / 10);
    }

    @Test
    void ctrlDragPosesTheLimbUnderTheMouseAndADragOrbits(FxRobot robot) {
        Vec3 eye = camera(robot);
        // a direction on the sphere's visible side, off its centre: where the mouse goes down
        Vec3 target = eye.normalize().plus(new Vec3(0.35, 0.1, 0)).normalize();
        Point2D at = project(robot, target);
        Point2D[] origin = new Point2D[1];
        robot.interact(() -> origin[0] = view.sphere().subScene().localToScreen(0, 0));
        Point2D screen = at.add(origin[0]);
        robot.press(KeyCode.CONTROL).moveTo(screen).press(MouseButton.PRIMARY).moveBy(1, 0).moveBy(-1, 0)
                .release(MouseButton.PRIMARY).release(KeyCode.CONTROL);
        LimbReadout r = view.model().readoutProperty().get();
        assertThat(Math.toDegrees(r.endpoint().angleTo(target))).as("posed endpoint").isLessThan(2);
        assertThat(robot.lookup("#verdict").queryAs(javafx.scene.control.Label.class).getText())
                .isEqualTo(r.verdict());
        robot.moveTo(screen).drag(MouseButton.PRIMARY).moveBy(60, 0).release(MouseButton.PRIMARY);
        assertThat(camera(robot).distanceTo(eye)).as("the camera orbited").isGreaterThan(0.5);
        assertThat(view.model().readoutProperty().get()).isEqualTo(r);
        robot.interact(() -> view.sphere().resetView());
        assertThat(camera(robot).distanceTo(eye)).isLessThan(1e-9);
        Vec3 from = new Vec3(-0.3, 0.5, -0.8).normalize();
        robot.interact(() -> view.sphere().lookFrom(from));
        assertThat(camera(robot).normalize().distanceTo(from)).as("looks from there").isLessThan(1e-9);
    }

    @Test
    void clickingATestPatternPicksItAndShowsItsArcs(FxRobot robot) {
        LimbScene s = view.model().sceneProperty().get();
        Vec3 eye = camera(robot).normalize();
        int best = 0;
        for (int i = 1; i < s.testCount(); i++) {
            if (s.testEndpoint(i).dot(eye) > s.testEndpoint(best).dot(eye)) {
                best = i; // the pattern nearest the middle of the picture: nothing in front of it
            }
        }
        Point2D[] origin = new Point2D[1];
        robot.interact(() -> origin[0] = view.sphere().subScene().localToScreen(0, 0));
        robot.clickOn(project(robot, s.testEndpoint(best)).add(origin[0]), MouseButton.PRIMARY);
        int picked = view.model().pickedProperty().get();
        assertThat(picked).isNotNegative();
        assertThat(Math.toDegrees(s.testEndpoint(picked).angleTo(s.testEndpoint(best)))).isLessThan(1.5);
        assertThat(view.model().arcsProperty().get()).isEqualTo(ArcSelection.PICKED);
    }

    @Test
    void theSphereIsDrawnWhereNothingElseIs(FxRobot robot) {
        WritableImage img = shot(robot);
        Point2D centre = project(robot, Vec3.ZERO);
        Point2D outside = new Point2D(5, 5);
        Color bg = img.getPixelReader().getColor((int) outside.getX(), (int) outside.getY());
        assertThat(distance(bg, SceneColors.BACKGROUND)).isLessThan(0.05);
        // halfway between the centre and the rim, left of the centre: sphere, not background
        Point2D rim = project(robot, new Vec3(-1, 0, 0));
        Point2D mid = centre.midpoint(rim);
        Color c = img.getPixelReader().getColor((int) mid.getX(), (int) mid.getY());
        assertThat(distance(c, SceneColors.BACKGROUND)).isGreaterThan(0.06);
    }
}
