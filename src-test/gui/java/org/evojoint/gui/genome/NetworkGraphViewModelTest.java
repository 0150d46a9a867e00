package org.evojoint.gui.genome;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleObjectProperty;

import org.evojoint.gui.fx.SampleFiles;
import org.evojoint.gui.shown.ShownMember;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;

/** The graph shows the selected member, and the shown net when no member is selected. */
class NetworkGraphViewModelTest {

    private final ObjectProperty<ShownMember> member = new SimpleObjectProperty<>();
    private final ObjectProperty<ShownNet> net = new SimpleObjectProperty<>();
    private final NetworkGraphViewModel vm = new NetworkGraphViewModel(member, net);

    @Test
    void aMemberComesFirstAndTheNetShowsWhenNoneIsSelected() {
        assertThat(vm.graphProperty().get()).isNull();
        assertThat(vm.titleProperty().get()).isEqualTo(NetworkGraphViewModel.NOTHING);

        NetFile file = NetFile.read(SampleFiles.file("nets/regular-cone-20.net.json"));
        net.set(new ShownNet(file, "regular-cone-20.net.json", null));
        assertThat(vm.graphProperty().get().links()).hasSize(file.network().topology().linkCount());
        assertThat(vm.titleProperty().get()).startsWith("Network of regular-cone-20.net.json: ");

        ShownMember m = Genomes.member(Genomes.SMALL, Genomes.handBuilt(), 5);
        member.set(m);
        assertThat(vm.graphProperty().get().links()).hasSize(3);
        assertThat(vm.titleProperty().get()).startsWith("Network of generation 2, rank 1: 1 hidden node in 1 layer, 3 links");

        vm.hover(4);
        assertThat(vm.statusProperty().get()).startsWith("h1: hidden ");
        member.set(null);
        assertThat(vm.statusProperty().get()).isEmpty();
        assertThat(vm.titleProperty().get()).startsWith("Network of regular-cone-20.net.json");
        net.set(null);
        assertThat(vm.graphProperty().get()).isNull();
    }
}
