package org.evojoint.gui.genome;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.evolution.Member;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.gui.shown.ShownMember;

/** The fittest member of a one-generation evolution of a tiny configuration of the regular cone, run by core. */
final class Evolved {

    private static ShownMember best;

    private Evolved() {
    }

    static synchronized ShownMember best() {
        if (best == null) {
            best = evolve();
        }
        return best;
    }

    private static void deleteTree(Path dir) throws IOException {
        try (java.util.stream.Stream<Path> files = Files.walk(dir)) {
            for (Path p : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }

    private static ShownMember evolve() {
        RunConfig config = ConfigReader.parse("{\"name\": \"genome-view\","
                + " \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"train\": 60, \"validation\": 30, \"test\": 30, \"seed\": 5},"
                + " \"evolution\": {\"maxHidden\": 10, \"population\": 6, \"generations\": 1, \"initialDensity\": 0.3,"
                + " \"seed\": 3}, \"training\": {\"maxEpochs\": 8}}");
        List<Generation> generations = new ArrayList<>();
        try {
            Path dir = Files.createTempDirectory("evojoint-genome-view");
            try (EvolutionRun run = EvolutionRun.create(config, dir.resolve("run"), false)) {
                run.run(1, new EvolutionListener() {
                    @Override
                    public void generationCompleted(Generation generation, EvolutionState state) {
                        generations.add(generation);
                    }
                });
                Member fittest = generations.get(0).members().stream()
                        .max(Comparator.comparingDouble(Member::fitness)).orElseThrow();
                return new ShownMember(fittest, run.layout(), generations.get(0).number(), 1);
            } finally {
                deleteTree(dir);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }
}
