package org.evojoint.experiment;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.List;

import org.evojoint.evolution.GenerationStats;
import org.evojoint.io.AtomicFiles;

/** {@code generations.csv}: one row of {@link GenerationStats} per generation. */
public final class GenerationsCsv {

    public static final String HEADER = "generation,best_fitness,mean_fitness,best_sse,best_mse,best_hidden,best_links,"
            + "best_epochs,mean_hidden,mean_links,mean_epochs,best_ever_fitness,seconds,elapsed_seconds";

    private GenerationsCsv() {
    }

    public static void write(Path path, List<GenerationStats> history) {
        AtomicFiles.writeText(path, w -> write(w, history));
    }

    static void write(Writer w, List<GenerationStats> history) throws IOException {
        w.write(HEADER);
        w.write('\n');
        for (GenerationStats g : history) {
            w.write(g.generation() + "," + g.bestFitness() + "," + g.meanFitness() + "," + g.bestSse() + ","
                    + g.bestMse() + "," + g.bestHidden() + "," + g.bestLinks() + "," + g.bestEpochs() + ","
                    + g.meanHidden() + "," + g.meanLinks() + "," + g.meanEpochs() + "," + g.bestEverFitness() + ","
                    + g.seconds() + "," + g.elapsedSeconds() + "\n");
        }
    }
}
