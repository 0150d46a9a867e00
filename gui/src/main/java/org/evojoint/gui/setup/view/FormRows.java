package org.evojoint.gui.setup.view;

import java.util.ArrayList;
import java.util.List;
import java.util.TreeMap;
import java.util.function.Predicate;
import java.util.function.Supplier;

import javafx.beans.property.BooleanProperty;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.LongProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.Property;
import javafx.beans.property.StringProperty;
import javafx.collections.MapChangeListener;
import javafx.css.PseudoClass;
import javafx.geometry.Insets;
import javafx.geometry.Pos;
import javafx.geometry.VPos;
import javafx.scene.Node;
import javafx.scene.control.Button;
import javafx.scene.control.CheckBox;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Control;
import javafx.scene.control.Label;
import javafx.scene.control.TextArea;
import javafx.scene.control.TextField;
import javafx.scene.control.Tooltip;
import javafx.scene.layout.ColumnConstraints;
import javafx.scene.layout.GridPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Priority;
import javafx.scene.layout.VBox;
import javafx.util.Duration;
import javafx.util.StringConverter;

import org.evojoint.gui.setup.SetupViewModel;
import org.evojoint.gui.setup.TextValues;
import org.evojoint.io.Labeled;
import org.evojoint.quaternion.Vec3;

/**
 * Rows of the setup form: a label, the field that edits one configuration key, and under the field the CLI's
 * message for that key when there is one (the field then has a red border). Text fields commit on Enter and when
 * they lose the focus, through the model's {@code commit...} methods, so a text that is not a value of the key is
 * reported like any other error; they show the property's value again whenever it changes.
 */
final class FormRows {

    /** The state of a field whose key has a message. */
    static final PseudoClass INVALID = PseudoClass.getPseudoClass("invalid");

    private final SetupViewModel model;
    private final GridPane grid = new GridPane();
    private int row;

    FormRows(SetupViewModel model) {
        this.model = model;
        grid.setHgap(10);
        grid.setVgap(6);
        grid.setPadding(new Insets(4, 4, 4, 4));
        ColumnConstraints labels = new ColumnConstraints();
        labels.setMinWidth(150);
        ColumnConstraints fields = new ColumnConstraints();
        fields.setHgrow(Priority.ALWAYS);
        fields.setFillWidth(true);
        ColumnConstraints defaults = new ColumnConstraints();
        defaults.setMinWidth(Control.USE_PREF_SIZE);
        grid.getColumnConstraints().setAll(labels, fields, defaults);
    }

    GridPane grid() {
        return grid;
    }

    TextField integer(String key, String label, IntegerProperty p) {
        TextField f = textField(key, () -> Integer.toString(p.get()), t -> model.commitInt(errorKey(key), t, p), p);
        add(key, label, f, f);
        return f;
    }

    TextField longInteger(String key, String label, LongProperty p) {
        TextField f = textField(key, () -> Long.toString(p.get()), t -> model.commitLong(errorKey(key), t, p), p);
        add(key, label, f, f);
        return f;
    }

    TextField number(String key, String label, DoubleProperty p) {
        TextField f = textField(key, () -> TextValues.format(p.get()),
                t -> model.commitNumber(errorKey(key), t, p), p);
        add(key, label, f, f);
        return f;
    }

    /** An optional number: blank for none, {@code blankMeans} saying what none means. */
    TextField optionalNumber(String key, String label, ObjectProperty<Double> p, String blankMeans) {
        TextField f = textField(key, () -> p.get() == null ? "" : TextValues.format(p.get()),
                t -> model.commitOptionalNumber(errorKey(key), t, p), p);
        f.setPromptText(blankMeans);
        add(key, label, f, f);
        return f;
    }

    TextField text(String key, String label, StringProperty p) {
        TextField f = new TextField();
        f.textProperty().bindBidirectional(p);
        add(key, label, f, f);
        return f;
    }

    /** Free text over a few wrapped lines. */
    TextArea textArea(String key, String label, StringProperty p) {
        TextArea a = new TextArea();
        a.setWrapText(true);
        a.setPrefRowCount(3);
        a.textProperty().bindBidirectional(p);
        add(key, label, a, a);
        return a;
    }

    CheckBox check(String key, String label, BooleanProperty p) {
        CheckBox c = new CheckBox();
        c.selectedProperty().bindBidirectional(p);
        add(key, label, c, c);
        return c;
    }

    <E extends Enum<E> & Labeled> ComboBox<E> choice(String key, String label, ObjectProperty<E> p, E[] values) {
        ComboBox<E> c = new ComboBox<>();
        c.getItems().setAll(values);
        c.setConverter(new StringConverter<>() {
            @Override
            public String toString(E e) {
                return e == null ? "" : e.label();
            }

            @Override
            public E fromString(String s) {
                return Labeled.fromLabel(c.getItems().get(0).getDeclaringClass(), s);
            }
        });
        c.valueProperty().bindBidirectional(p);
        add(key, label, c, c);
        return c;
    }

    /**
     * A direction: the principal axes as presets, and its three components, shown to six digits (unit vectors'
     * full digits do not fit) and committed only when one of them is edited.
     */
    HBox direction(String key, String label, ObjectProperty<Vec3> p) {
        TextField[] xyz = new TextField[3];
        String[] shown = new String[3];
        Runnable commit = () -> {
            boolean edited = false;
            for (int i = 0; i < 3; i++) {
                edited |= !xyz[i].getText().equals(shown[i]);
            }
            if (edited) {
                model.commitDirection(errorKey(key), xyz[0].getText(), xyz[1].getText(), xyz[2].getText(), p);
            }
        };
        Runnable show = () -> {
            Vec3 v = p.get();
            double[] c = v == null ? new double[3] : v.toArray();
            for (int i = 0; i < 3; i++) {
                shown[i] = TextValues.formatShort(c[i]);
                xyz[i].setText(shown[i]);
            }
        };
        HBox box = new HBox(4);
        box.setAlignment(Pos.CENTER_LEFT);
        for (Vec3 axis : List.of(Vec3.X, Vec3.Y, Vec3.Z)) {
            String name = axis == Vec3.X ? "X" : axis == Vec3.Y ? "Y" : "Z";
            Button b = new Button(name);
            b.setId(id(key) + "-" + name);
            b.setOnAction(e -> p.set(axis));
            b.setMinWidth(Control.USE_PREF_SIZE);
            box.getChildren().add(b);
        }
        for (int i = 0; i < 3; i++) {
            TextField f = new TextField();
            f.setId(id(key) + "-" + "xyz".charAt(i));
            f.setPrefColumnCount(6);
            HBox.setHgrow(f, Priority.ALWAYS);
            commitOnLeave(f, commit);
            xyz[i] = f;
            box.getChildren().add(f);
        }
        p.addListener((o, a, b) -> show.run());
        model.replacedProperty().addListener((o, a, b) -> show.run());
        show.run();
        add(key, label, box, xyz);
        return box;
    }

    /** A row for a control made elsewhere; {@code marked} get the red border when the key has a message. */
    void custom(String key, String label, Node control, Node... marked) {
        add(key, label, control, marked);
    }

    /** A full-width row (buttons under a section). */
    void wide(Node node) {
        grid.add(node, 0, row++, 3, 1);
    }

    /** A field showing {@code shown}, committing its text with {@code commit} when the user has changed it. */
    private TextField textField(String key, Supplier<String> shown, Predicate<String> commit, Property<?> p) {
        TextField f = new TextField(shown.get());
        String[] last = {f.getText()};
        commitOnLeave(f, () -> {
            if (!f.getText().equals(last[0]) || model.errors().containsKey(errorKey(key))) {
                commit.test(f.getText());
            }
        });
        javafx.beans.InvalidationListener show = x -> {
            last[0] = shown.get();
            f.setText(last[0]);
        };
        p.addListener(show);
        model.replacedProperty().addListener((o, a, b) -> show.invalidated(o));
        return f;
    }

    /** Runs {@code commit} on Enter and when {@code f} loses the focus. */
    static void commitOnLeave(TextField f, Runnable commit) {
        f.setOnAction(e -> commit.run());
        f.focusedProperty().addListener((o, was, is) -> {
            if (!is) {
                commit.run();
            }
        });
    }

    private void add(String key, String label, Node control, Node... marked) {
        control.setId(control.getId() == null ? id(key) : control.getId());
        Label name = new Label(label);
        name.setMinWidth(Control.USE_PREF_SIZE);
        name.setLabelFor(control);
        Tooltip tip = new Tooltip(KeyHelp.tooltip(key));
        tip.setShowDelay(Duration.millis(300));
        tip.setWrapText(true);
        tip.setMaxWidth(420);
        name.setTooltip(tip);
        if (control instanceof Control c) {
            c.setTooltip(tip);
        }
        Label message = new Label();
        message.setId(id(key) + "-error");
        message.getStyleClass().add("field-error");
        message.setWrapText(true);
        message.setMaxWidth(Double.MAX_VALUE);
        VBox cell = new VBox(2, control, message);
        GridPane.setValignment(name, VPos.TOP);
        name.setPadding(new Insets(4, 0, 0, 0));
        grid.add(name, 0, row);
        grid.add(cell, 1, row);
        if (showsDefault(key)) {
            Label def = new Label("default " + KeyHelp.of(key).defaultValue().replace("null", "none"));
            def.setId(id(key) + "-default");
            def.getStyleClass().add("field-default");
            def.setMinWidth(Control.USE_PREF_SIZE);
            def.setPadding(new Insets(4, 0, 0, 0));
            GridPane.setValignment(def, VPos.TOP);
            grid.add(def, 2, row);
        }
        row++;
        String errorKey = errorKey(key);
        Runnable refresh = () -> {
            List<String> messages = new ArrayList<>();
            new TreeMap<>(model.errors()).forEach((k, v) -> {
                if (k.equals(errorKey) || k.startsWith(errorKey + "[")) {
                    messages.add(v);
                }
            });
            message.setText(String.join("\n", messages));
            message.setVisible(!messages.isEmpty());
            message.setManaged(!messages.isEmpty());
            for (Node n : marked) {
                n.pseudoClassStateChanged(INVALID, !messages.isEmpty());
            }
        };
        model.errors().addListener((MapChangeListener<String, String>) c -> refresh.run());
        refresh.run();
    }

    /** The sections with defaults worth showing (Table I's, the dataset's); the others' are "required". */
    private static boolean showsDefault(String key) {
        return key.startsWith("dataset.") || key.startsWith("evolution.") || key.startsWith("training.");
    }

    /** The key of the messages about {@code key}. */
    static String errorKey(String key) {
        return KeyHelp.fileKey(key);
    }

    /** A node id for {@code key}: {@code dataset-train}. */
    static String id(String key) {
        return key.replace('.', '-');
    }
}
