package org.evojoint.gui.genome;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleObjectProperty;

import org.evojoint.gui.shown.ShownMember;
import org.junit.jupiter.api.Test;

/** The grid follows the selected member, and the hover line describes cells. */
class GenomeGridViewModelTest {

    private final ObjectProperty<ShownMember> member = new SimpleObjectProperty<>();
    private final GenomeGridViewModel vm = new GenomeGridViewModel(member);

    @Test
    void withoutAMemberThereIsNoGrid() {
        assertThat(vm.gridProperty().get()).isNull();
        assertThat(vm.titleProperty().get()).isEqualTo(GenomeGridViewModel.NO_MEMBER);
    }

    @Test
    void selectingAMemberShowsItsGenomeAndClearingItEmptiesTheView() {
        member.set(Genomes.member(Genomes.SMALL, Genomes.handBuilt(), 3));

        assertThat(vm.gridProperty().get().size()).isEqualTo(11);
        assertThat(vm.gridProperty().get().cell(5, 1).expressed()).isFalse();
        assertThat(vm.titleProperty().get()).startsWith("Genome of generation 2, rank 1: 1 of 3 hidden nodes active");

        vm.hover(5, 1);
        assertThat(vm.statusProperty().get()).contains("ix (node 1) -> h2 (node 5)", "intron");
        vm.hover(11, 0);
        assertThat(vm.statusProperty().get()).isEmpty();

        vm.hover(4, 0);
        member.set(null);
        assertThat(vm.gridProperty().get()).isNull();
        assertThat(vm.statusProperty().get()).isEmpty();
        assertThat(vm.titleProperty().get()).isEqualTo(GenomeGridViewModel.NO_MEMBER);
    }

    @Test
    void aGenomeOfAnotherLayoutIsReportedInOneLine() {
        ShownMember other = Genomes.randomMember(Genomes.layered(4), 2, 0.5);

        member.set(new ShownMember(other.member(), Genomes.SMALL, 2, 1));

        assertThat(vm.gridProperty().get()).isNull();
        assertThat(vm.titleProperty().get()).startsWith("Genome of generation 2, rank 1 not shown: ")
                .contains("the genome has " + other.member().genome().length() + " bits, the layout "
                        + Genomes.SMALL.length()).doesNotContain("\n");
    }

    @Test
    void aMemberSelectedBeforeTheModelIsMadeIsShown() {
        ObjectProperty<ShownMember> selected = new SimpleObjectProperty<>(Genomes.randomMember(Genomes.SMALL, 4, 0.5));

        assertThat(new GenomeGridViewModel(selected).gridProperty().get()).isNotNull();
    }
}
