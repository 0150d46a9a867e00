package org.evojoint.gui.setup;

import java.util.List;
import java.util.Optional;
import java.util.TreeMap;

import javafx.beans.Observable;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.beans.property.SimpleObjectProperty;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.constraint.Constraint;
import org.evojoint.io.InvalidValueException;
import org.evojoint.quaternion.Vec3;

/**
 * The sphere preview's model: the edited constraint's boundary as curves of directions, the valid region as
 * evenly spread directions that core's constraint contains, the centre, the limb axis and the polygon's vertices, the view's rotation, and the screen-to-sphere mapping that turns a click into
 * a polygon vertex. It follows a {@link SetupViewModel}; the boundary is drawn even while the constraint is
 * degenerate (with core's message in {@link #messageProperty()}), so that the user sees what is wrong.
 * No toolkit: call it on the UI thread.
 */
public final class SpherePreviewViewModel {

    /** The first view: a little from the side and from above, so that a constraint about +Y is seen in the round. */
    public static final SphereProjection START = new SphereProjection(-30, 50);

    /** How far {@link #faceCenter()} tilts the view away from looking straight at the centre, in degrees. */
    static final double FACE_TILT_DEG = 35;

    /** Directions spread evenly over the sphere, whose valid ones show the valid region. */
    static final List<Vec3> SAMPLES = fibonacciSphere(2400);

    /** Degrees the view turns per pixel dragged, for a sphere of radius 200 pixels (scaled with the radius). */
    private static final double DEG_PER_PIXEL_AT_200 = 0.5;

    private final SetupViewModel setup;
    private final ObjectProperty<SphereProjection> projection = new SimpleObjectProperty<>(this, "projection", START);
    private final ReadOnlyObjectWrapper<List<List<Vec3>>> boundary = new ReadOnlyObjectWrapper<>(this, "boundary",
            List.of());
    private final ReadOnlyObjectWrapper<List<Vec3>> vertices = new ReadOnlyObjectWrapper<>(this, "vertices",
            List.of());
    private final ReadOnlyObjectWrapper<Vec3> center = new ReadOnlyObjectWrapper<>(this, "center");
    private final ReadOnlyObjectWrapper<Vec3> limbAxis = new ReadOnlyObjectWrapper<>(this, "limbAxis");
    private final ReadOnlyObjectWrapper<List<Vec3>> validPoints = new ReadOnlyObjectWrapper<>(this, "validPoints",
            List.of());
    private final ReadOnlyStringWrapper message = new ReadOnlyStringWrapper(this, "message", "");

    public SpherePreviewViewModel(SetupViewModel setup) {
        this.setup = setup;
        for (Observable o : List.<Observable>of(setup.shapeProperty(), setup.coneCenterProperty(),
                setup.coneRadiusDegProperty(), setup.polygonCenterProperty(), setup.vertices(),
                setup.limbAxisProperty())) {
            o.addListener(x -> refreshGeometry());
        }
        setup.errors().addListener((Observable x) -> refreshMessage());
        refreshGeometry();
        refreshMessage();
    }

    private void refreshGeometry() {
        boolean polygon = setup.shapeProperty().get() == ConstraintConfig.Shape.POLYGON;
        Vec3 c = direction(polygon ? setup.polygonCenterProperty().get() : setup.coneCenterProperty().get());
        center.set(c);
        limbAxis.set(direction(setup.limbAxisProperty().get()));
        if (polygon) {
            List<Vec3> vs = setup.vertices().stream().map(SpherePreviewViewModel::direction).toList();
            vertices.set(vs.stream().filter(v -> v != null).toList());
            boundary.set(BoundaryCurves.polygon(vertices.get()));
        } else {
            vertices.set(List.of());
            double r = setup.coneRadiusDegProperty().get();
            boundary.set(c != null && r > 0 && r < 180 ? List.of(BoundaryCurves.circle(c, r)) : List.of());
        }
        validPoints.set(validSamples(polygon));
    }

    /** The samples core's constraint contains, or none while the constraint section does not build. */
    private List<Vec3> validSamples(boolean polygon) {
        Constraint built;
        try {
            built = (polygon ? new ConstraintConfig.Polygon(setup.polygonCenterProperty().get(),
                    List.copyOf(setup.vertices()))
                    : new ConstraintConfig.Cone(setup.coneCenterProperty().get(), setup.coneRadiusDegProperty().get()))
                    .build();
        } catch (InvalidValueException e) {
            return List.of(); // the form shows why; the boundary is still drawn
        }
        return SAMPLES.stream().filter(v -> built.contains(v.x(), v.y(), v.z())).toList();
    }

    /** {@code n} directions in a Fibonacci spiral: about equal areas each, with no clustering at the poles. */
    private static List<Vec3> fibonacciSphere(int n) {
        double golden = Math.PI * (3 - Math.sqrt(5));
        List<Vec3> out = new java.util.ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            double y = 1 - 2 * (i + 0.5) / n;
            double r = Math.sqrt(1 - y * y);
            out.add(new Vec3(r * Math.cos(golden * i), y, r * Math.sin(golden * i)));
        }
        return List.copyOf(out);
    }

    private void refreshMessage() {
        // the constraint's problems, in key order: a degenerate polygon's message names the vertices at fault
        message.set(String.join("; ", new TreeMap<>(setup.errors()).entrySet().stream()
                .filter(e -> e.getKey().startsWith("constraint.")).map(e -> e.getValue()).toList()));
    }

    /** The unit direction of {@code v}, or null when it has none. */
    private static Vec3 direction(Vec3 v) {
        return v != null && v.isFinite() && v.norm() > 1e-12 ? v.normalize() : null;
    }

    /** The direction seen at screen point {@code (x, y)} of the unit disc, empty off the sphere. */
    public Optional<Vec3> pointAt(double x, double y) {
        return projection.get().unproject(x, y);
    }

    /**
     * Adds the direction seen at {@code (x, y)} as the polygon vertex at {@code index} (clamped to the list).
     *
     * @return false, adding nothing, when the constraint is not a polygon or the point is off the sphere
     */
    public boolean addVertexAt(double x, double y, int index) {
        if (setup.shapeProperty().get() != ConstraintConfig.Shape.POLYGON) {
            return false;
        }
        Optional<Vec3> v = pointAt(x, y);
        v.ifPresent(p -> setup.insertVertex(index, p));
        return v.isPresent();
    }

    /**
     * Turns the view towards the constraint's centre: the centre in the middle, tilted {@link #FACE_TILT_DEG} so
     * that the limb axis and the boundary are seen at a slant rather than edge-on.
     */
    public void faceCenter() {
        Vec3 c = center.get();
        if (c != null) {
            SphereProjection p = SphereProjection.facing(c);
            projection.set(p.turned(0, p.pitchDeg() > 0 ? -FACE_TILT_DEG : FACE_TILT_DEG));
        }
    }

    /** Turns the view by a drag of {@code (dx, dy)} pixels on a sphere drawn with radius {@code radius} pixels. */
    public void drag(double dx, double dy, double radius) {
        double k = DEG_PER_PIXEL_AT_200 * 200 / Math.max(radius, 1);
        projection.set(projection.get().turned(dx * k, dy * k));
    }

    /** The view's rotation; set it to turn the view. */
    public ObjectProperty<SphereProjection> projectionProperty() { return projection; }
    /** The boundary: curves of unit directions, each to be drawn as a polyline. */
    public ReadOnlyObjectProperty<List<List<Vec3>>> boundaryProperty() { return boundary.getReadOnlyProperty(); }
    /** The polygon's vertices as unit directions, in order; empty for a cone. */
    public ReadOnlyObjectProperty<List<Vec3>> verticesProperty() { return vertices.getReadOnlyProperty(); }
    /** The constraint's centre as a unit direction; null while it is no direction. */
    public ReadOnlyObjectProperty<Vec3> centerProperty() { return center.getReadOnlyProperty(); }
    /** The limb's rest direction, unit; null while it is no direction. */
    public ReadOnlyObjectProperty<Vec3> limbAxisProperty() { return limbAxis.getReadOnlyProperty(); }
    /** Directions spread evenly over the sphere that the constraint contains (none while it is not valid). */
    public ReadOnlyObjectProperty<List<Vec3>> validPointsProperty() { return validPoints.getReadOnlyProperty(); }
    /** Core's messages about the constraint (a degenerate polygon's, ...), empty when it is valid. */
    public ReadOnlyStringProperty messageProperty() { return message.getReadOnlyProperty(); }
}
