package org.evojoint.gui.genome;

import javafx.beans.property.ObjectProperty;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.ReadOnlyStringWrapper;

import org.evojoint.gui.shown.ShownMember;
import org.evojoint.gui.shown.ShownNet;

/**
 * The network graph's model: the {@link NetworkGraph} of the selected member, or, when no member is selected, of
 * the shown net (a net opened from JSON, a run's best net); a title naming which; and the hovered node's line.
 */
public final class NetworkGraphViewModel {

    static final String NOTHING = "No network: select an individual in the run's population, or open a net file.";

    private final ObjectProperty<ShownMember> member;
    private final ObjectProperty<ShownNet> net;
    private final ReadOnlyObjectWrapper<NetworkGraph> graph = new ReadOnlyObjectWrapper<>(this, "graph");
    private final ReadOnlyStringWrapper title = new ReadOnlyStringWrapper(this, "title", NOTHING);
    private final ReadOnlyStringWrapper status = new ReadOnlyStringWrapper(this, "status", "");

    /** A model following {@code member} first and {@code net} when no member is selected (the workspace's). */
    public NetworkGraphViewModel(ObjectProperty<ShownMember> member, ObjectProperty<ShownNet> net) {
        this.member = member;
        this.net = net;
        member.addListener((o, was, now) -> update());
        net.addListener((o, was, now) -> update());
        update();
    }

    private void update() {
        status.set("");
        ShownMember m = member.get();
        ShownNet n = net.get();
        if (m != null) {
            show(NetworkGraph.of(m.member().network()), m.label());
        } else if (n != null) {
            show(NetworkGraph.of(n.net().network()), n.label());
        } else {
            graph.set(null);
            title.set(NOTHING);
        }
    }

    private void show(NetworkGraph g, String label) {
        graph.set(g);
        title.set("Network of " + label + ": " + g.summary());
    }

    /** The graph shown; null when there is no network. */
    public ReadOnlyObjectProperty<NetworkGraph> graphProperty() {
        return graph.getReadOnlyProperty();
    }

    public ReadOnlyStringProperty titleProperty() {
        return title.getReadOnlyProperty();
    }

    /** The hovered node's description, or empty. */
    public ReadOnlyStringProperty statusProperty() {
        return status.getReadOnlyProperty();
    }

    /** The pointer is over node {@code node} of the graph; -1 clears the status. */
    public void hover(int node) {
        NetworkGraph g = graph.get();
        status.set(g == null || node < 0 || node >= g.nodes().size() ? "" : g.describe(node));
    }
}
