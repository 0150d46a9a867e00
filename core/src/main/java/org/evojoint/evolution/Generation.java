package org.evojoint.evolution;

import java.util.ArrayList;
import java.util.List;

/**
 * A completed generation as a viewer sees it: its statistics and every member in population order. Immutable.
 */
public record Generation(GenerationStats stats, List<Member> members) {

    public Generation {
        members = List.copyOf(members);
    }

    /** The generation of {@code stats} made of {@code population}, in order. */
    public static Generation of(GenerationStats stats, List<Individual> population) {
        List<Member> m = new ArrayList<>(population.size());
        for (int i = 0; i < population.size(); i++) {
            m.add(Member.of(i, population.get(i)));
        }
        return new Generation(stats, m);
    }

    public int number() {
        return stats.generation();
    }
}
