package org.evojoint.gui.limb;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.Consumer;

import javafx.geometry.Point3D;
import javafx.scene.AmbientLight;
import javafx.scene.Group;
import javafx.scene.Node;
import javafx.scene.PerspectiveCamera;
import javafx.scene.PointLight;
import javafx.scene.SceneAntialiasing;
import javafx.scene.SubScene;
import javafx.scene.image.WritableImage;
import javafx.scene.input.MouseButton;
import javafx.scene.input.MouseEvent;
import javafx.scene.input.PickResult;
import javafx.scene.paint.Color;
import javafx.scene.paint.PhongMaterial;
import javafx.scene.shape.CullFace;
import javafx.scene.shape.Cylinder;
import javafx.scene.shape.MeshView;
import javafx.scene.shape.Sphere;
import javafx.scene.shape.TriangleMesh;
import javafx.scene.transform.Rotate;
import javafx.scene.transform.Translate;

import org.evojoint.quaternion.Vec3;

/**
 * The 3D scene of the limb views: the unit sphere (translucent, drawn last so that what lies behind it shows
 * through), the axes (X red, Y green, Z blue), named mesh layers coloured through palettes, and named limbs
 * (cylinders from the origin to an endpoint), seen by an orbiting camera. Mouse: drag orbits, right or middle
 * drag (or shift-drag) pans, the wheel zooms; ctrl-drag (or any drag in limb mode, {@link #setLimbMode}) reports
 * the point of the sphere under the mouse to {@link #setOnLimbDrag}; a click on a pickable layer reports the
 * face hit to {@link #setOnPick}. World coordinates are the core's: Y up on the screen at rest.
 */
public final class SphereView {

    /**
     * Whether edges are antialiased (multisampling), unless started with {@code -Devojoint.antialiasing=false}:
     * Mesa's software renderer takes about twice the CPU time per frame with it (docs/performance.md).
     */
    static final boolean ANTIALIASING = Boolean.parseBoolean(System.getProperty("evojoint.antialiasing", "true"));
    /** The radius of the knob at a limb's end. */
    private static final double KNOB = 0.028;
    private static final double DEFAULT_YAW = -35, DEFAULT_PITCH = -20, DEFAULT_DISTANCE = 5.4;

    private final Group layers = new Group();
    private final Group limbs = new Group();
    private final Group world = new Group();
    private final Map<String, MeshView> meshes = new LinkedHashMap<>();
    private final Map<String, Palette> palettes = new LinkedHashMap<>();
    private final Map<String, Cylinder> limbNodes = new LinkedHashMap<>();
    private final Map<String, Sphere> limbEnds = new LinkedHashMap<>();
    private final AmbientLight flat = new AmbientLight(Color.WHITE);
    private final PointLight key = new PointLight(Color.gray(0.6));
    private final AmbientLight fill = new AmbientLight(Color.gray(0.4));
    private final Sphere sphere = new Sphere(1, 64);
    private final PerspectiveCamera camera = new PerspectiveCamera(true);
    private final Rotate yaw = new Rotate(DEFAULT_YAW, Rotate.Y_AXIS);
    private final Rotate pitch = new Rotate(DEFAULT_PITCH, Rotate.X_AXIS);
    private final Translate pan = new Translate();
    private final Translate dolly = new Translate(0, 0, -DEFAULT_DISTANCE);
    private final SubScene subScene;
    private Consumer<Vec3> onLimbDrag = v -> { };
    private Consumer<String[]> onPick = p -> { };
    private boolean limbMode;
    private double lastX, lastY;

    public SphereView(double width, double height) {
        // es2 blends a material's colour as if it were premultiplied by its alpha: premultiply it here, or the
        // sphere adds its colour to what lies behind and washes it out to white
        double alpha = 0.28;
        sphere.setMaterial(new PhongMaterial(Color.rgb((int) (70 * alpha), (int) (95 * alpha), (int) (130 * alpha),
                alpha)));
        sphere.setId("sphere");
        world.getChildren().addAll(axis(Vec3.X, Color.rgb(200, 40, 40)), axis(Vec3.Y, Color.rgb(40, 150, 40)),
                axis(Vec3.Z, Color.rgb(40, 80, 200)), layers, limbs, sphere);
        // the camera looks along +Z of its own frame with +Y down the screen; turning it half a turn about X makes
        // world +Y point up and +Z towards the viewer
        camera.setNearClip(0.01);
        camera.setFarClip(100);
        camera.setFieldOfView(32);
        camera.getTransforms().addAll(yaw, pitch, new Rotate(180, Rotate.X_AXIS), pan, dolly);
        Group rig = new Group(camera, key);
        key.getTransforms().addAll(yaw, pitch, new Rotate(180, Rotate.X_AXIS), new Translate(-1.5, -2, -6));
        key.getScope().addAll(limbs, world.getChildren().get(0), world.getChildren().get(1),
                world.getChildren().get(2));
        fill.getScope().addAll(key.getScope());
        flat.getScope().addAll(layers, sphere); // the sphere unshaded: an even tint over what lies behind
        Group root = new Group(world, rig, flat, fill);
        subScene = new SubScene(root, width, height, true, ANTIALIASING ? SceneAntialiasing.BALANCED
                : SceneAntialiasing.DISABLED);
        subScene.setCamera(camera);
        subScene.setFill(Color.rgb((SceneColors.BACKGROUND >> 16) & 255, (SceneColors.BACKGROUND >> 8) & 255,
                SceneColors.BACKGROUND & 255));
        subScene.setOnMousePressed(this::pressed);
        subScene.setOnMouseDragged(this::dragged);
        subScene.setOnMouseClicked(this::clicked);
        subScene.setOnScroll(e -> zoom(Math.pow(1.0015, -e.getDeltaY())));
    }

    private static Node axis(Vec3 d, Color c) {
        Cylinder cyl = new Cylinder(0.006, 1.35, 8);
        cyl.setMaterial(new PhongMaterial(c));
        place(cyl, d.times(1.35));
        cyl.setMouseTransparent(true);
        return cyl;
    }

    /** Puts the Y-aligned, centred cylinder {@code c} between the origin and {@code end}. */
    private static void place(Cylinder c, Vec3 end) {
        double len = end.norm();
        Vec3 d = len > 0 ? end.times(1 / len) : Vec3.Y;
        Vec3 ax = Vec3.Y.cross(d);
        double angle = Math.toDegrees(Math.atan2(ax.norm(), d.y()));
        Point3D rotAxis = ax.norm() > 1e-12 ? new Point3D(ax.x(), ax.y(), ax.z()) : Rotate.X_AXIS;
        c.setHeight(len);
        c.getTransforms().setAll(new Translate(end.x() / 2, end.y() / 2, end.z() / 2), new Rotate(angle, rotAxis));
    }

    public SubScene subScene() {
        return subScene;
    }

    /** The translucent unit sphere (for tests that look for it). */
    public Sphere sphere() {
        return sphere;
    }

    /**
     * Shows {@code mesh} as the layer {@code name} (replacing what the layer showed) in the colours of
     * {@code palette}; a pickable layer reports clicks on it.
     */
    public void setLayer(String name, MeshData mesh, Palette palette, boolean pickable) {
        MeshView v = meshes.computeIfAbsent(name, n -> {
            MeshView mv = new MeshView(new TriangleMesh());
            mv.setId(n);
            mv.setCullFace(CullFace.NONE);
            layers.getChildren().add(mv);
            return mv;
        });
        TriangleMesh m = (TriangleMesh) v.getMesh();
        m.getPoints().setAll(mesh.points());
        m.getTexCoords().setAll(mesh.texCoords());
        m.getFaces().setAll(mesh.faces());
        if (palettes.put(name, palette) != palette) { // a new texture only for a new palette: trails change per frame
            PhongMaterial mat = new PhongMaterial(Color.WHITE);
            mat.setDiffuseMap(image(palette));
            v.setMaterial(mat);
        }
        v.setMouseTransparent(!pickable);
        v.setVisible(!mesh.isEmpty());
    }

    /** The palette as an image one texel high, which a mesh's {@code u} coordinates index. */
    static WritableImage image(Palette p) {
        WritableImage img = new WritableImage(p.size(), 1);
        for (int i = 0; i < p.size(); i++) {
            img.getPixelWriter().setArgb(i, 0, p.argb(i));
        }
        return img;
    }

    /**
     * Shows the limb {@code name} from the origin to {@code endpoint} in colour {@code rgb}, with a knob at the end
     * (limbs a few degrees apart overlap along their length, their ends do not), or hides it (null).
     */
    public void setLimb(String name, Vec3 endpoint, int rgb, double radius) {
        PhongMaterial paint = new PhongMaterial(Color.rgb((rgb >> 16) & 255, (rgb >> 8) & 255, rgb & 255));
        Cylinder c = limbNodes.computeIfAbsent(name, n -> {
            Cylinder cyl = new Cylinder(radius, 1, 16);
            cyl.setId(n);
            cyl.setMaterial(paint);
            cyl.setMouseTransparent(true);
            limbs.getChildren().add(cyl);
            return cyl;
        });
        Sphere knob = limbEnds.computeIfAbsent(name, n -> {
            Sphere s = new Sphere(KNOB, 16); // one size for all: a thin limb's knob would hide in a thick one's
            s.setMaterial(paint);
            s.setMouseTransparent(true);
            limbs.getChildren().add(s);
            return s;
        });
        c.setVisible(endpoint != null);
        knob.setVisible(endpoint != null);
        if (endpoint != null) {
            place(c, endpoint);
            knob.getTransforms().setAll(new Translate(endpoint.x(), endpoint.y(), endpoint.z()));
        }
    }

    /** Called with the unit direction under the mouse while the limb is dragged. */
    public void setOnLimbDrag(Consumer<Vec3> handler) {
        onLimbDrag = handler;
    }

    /** Called with {@code {layer name, face index}} when a pickable layer is clicked. */
    public void setOnPick(Consumer<String[]> handler) {
        onPick = handler;
    }

    /** In limb mode every primary drag poses the limb; otherwise only a ctrl-drag does. */
    public void setLimbMode(boolean on) {
        limbMode = on;
    }

    /** Turns the camera by {@code dYaw} degrees about the vertical and {@code dPitch} about the horizontal. */
    public void orbit(double dYaw, double dPitch) {
        yaw.setAngle(yaw.getAngle() + dYaw);
        pitch.setAngle(Math.max(-89, Math.min(89, pitch.getAngle() + dPitch)));
    }

    /**
     * Turns the camera to look at the sphere's centre from the direction {@code dir}, raised or lowered to at most
     * 50 degrees from the horizontal (from straight above, what lies far from the top is crowded at the rim),
     * keeping its distance.
     */
    public void lookFrom(Vec3 dir) {
        if (!dir.isFinite() || dir.norm() < 1e-9) {
            return;
        }
        Vec3 d = dir.normalize();
        // the camera sits at distance r in direction (cos p sin y, -sin p, cos p cos y) for pitch p and yaw y
        pitch.setAngle(Math.max(-50, Math.min(50, -Math.toDegrees(Math.asin(d.y())))));
        yaw.setAngle(Math.toDegrees(Math.atan2(d.x(), d.z())));
    }

    public void zoom(double factor) {
        dolly.setZ(Math.max(-30, Math.min(-1.3, dolly.getZ() * factor)));
    }

    /** The camera back at its first position. */
    public void resetView() {
        yaw.setAngle(DEFAULT_YAW);
        pitch.setAngle(DEFAULT_PITCH);
        pan.setX(0);
        pan.setY(0);
        dolly.setZ(-DEFAULT_DISTANCE);
    }

    private boolean posesLimb(MouseEvent e) {
        return e.getButton() == MouseButton.PRIMARY && (limbMode || e.isControlDown());
    }

    private void pressed(MouseEvent e) {
        lastX = e.getSceneX();
        lastY = e.getSceneY();
        if (posesLimb(e)) {
            limbDrag(e.getPickResult());
        }
    }

    private void dragged(MouseEvent e) {
        double dx = e.getSceneX() - lastX, dy = e.getSceneY() - lastY;
        lastX = e.getSceneX();
        lastY = e.getSceneY();
        if (posesLimb(e)) {
            limbDrag(e.getPickResult());
        } else if (e.getButton() == MouseButton.PRIMARY && !e.isShiftDown()) {
            orbit(dx * 0.4, -dy * 0.4);
        } else {
            double scale = -dolly.getZ() / subScene.getHeight() * 0.6;
            pan.setX(pan.getX() - dx * scale);
            pan.setY(pan.getY() - dy * scale);
        }
    }

    private void limbDrag(PickResult p) {
        Node n = p.getIntersectedNode();
        if (n == null || p.getIntersectedPoint() == null) {
            return;
        }
        Point3D s = n.localToScene(p.getIntersectedPoint(), false);
        Vec3 v = new Vec3(s.getX(), s.getY(), s.getZ());
        if (v.norm() > 0.5) {
            onLimbDrag.accept(v.normalize());
        }
    }

    private void clicked(MouseEvent e) {
        if (!e.isStillSincePress() || posesLimb(e) || e.getButton() != MouseButton.PRIMARY) {
            return;
        }
        PickResult p = e.getPickResult();
        if (p.getIntersectedNode() instanceof MeshView mv && mv.getId() != null && meshes.containsKey(mv.getId())
                && p.getIntersectedFace() >= 0) {
            onPick.accept(new String[] {mv.getId(), Integer.toString(p.getIntersectedFace())});
        }
    }
}
