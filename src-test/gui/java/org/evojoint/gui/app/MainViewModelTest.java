package org.evojoint.gui.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConfigWriter;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.Split;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.run.RunState;
import org.evojoint.gui.shown.ShownDataset;
import org.evojoint.gui.workspace.Workspace;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The window's document logic without the toolkit: title and dirty flag, opening each kind, saving, exporting. */
class MainViewModelTest {

    @TempDir
    Path dir;

    ScriptedDialogs dialogs;
    MainViewModel model;
    Workspace ws;

    @BeforeEach
    void setUp() {
        dialogs = new ScriptedDialogs();
        model = AppFixtures.model(dir, dialogs);
        ws = model.workspace();
    }

    private Path copyOfSample(String name) throws IOException {
        return Files.copy(AppFixtures.sample(name), dir.resolve(name));
    }

    @Test
    void theTitleIsTheNameAndFileWithAStarWhileUnsaved() throws IOException {
        assertThat(model.titleProperty().get()).isEqualTo("untitled — unsaved, new");
        Path file = copyOfSample("regular-cone-20.json");

        assertThat(model.openConfiguration(file)).isTrue();
        assertThat(model.titleProperty().get()).isEqualTo("regular-cone-20 — regular-cone-20.json");
        assertThat(model.currentFileProperty().get()).isEqualTo(file);

        ws.setup().trainProperty().set(200);
        assertThat(model.titleProperty().get()).isEqualTo("regular-cone-20 — regular-cone-20.json*");
        ws.setup().nameProperty().set("renamed");
        assertThat(model.titleProperty().get()).isEqualTo("renamed — regular-cone-20.json*");

        assertThat(model.save()).isTrue();
        assertThat(model.titleProperty().get()).isEqualTo("renamed — regular-cone-20.json");
        assertThat(ConfigReader.read(file).dataset().train()).isEqualTo(200);
    }

    @Test
    void aSampleOpensAsAnUnsavedCopyThatSaveAsksAPlaceFor() throws IOException {
        Path sample = AppFixtures.sample("irregular-shoulder.json");
        String before = Files.readString(sample);

        assertThat(model.newFromSample(sample)).isTrue();
        assertThat(model.currentFileProperty().get()).isNull();
        assertThat(model.titleProperty().get())
                .isEqualTo("irregular-shoulder — unsaved, sample irregular-shoulder.json");

        Path target = dir.resolve("mine.json");
        dialogs.answer(target);
        assertThat(model.save()).isTrue();
        assertThat(dialogs.asked).containsExactly("Save configuration irregular-shoulder.json");
        assertThat(ConfigReader.read(target)).isEqualTo(ConfigReader.read(sample));
        assertThat(model.currentFileProperty().get()).isEqualTo(target);
        assertThat(Files.readString(sample)).isEqualTo(before);
    }

    @Test
    void savedConfigurationsAreWhatTheCliReadsAndTheCliWrittenOnesOpen() throws IOException {
        RunConfig tiny = AppFixtures.tiny(3);
        Path cliFile = Files.writeString(dir.resolve("cli.json"), ConfigWriter.toJsonString(tiny));

        assertThat(model.open(cliFile)).isTrue();
        assertThat(ws.setup().config()).contains(tiny);

        ws.setup().generationsProperty().set(7);
        Path saved = dir.resolve("out/saved.json");
        assertThat(model.saveTo(saved)).isTrue();
        RunConfig read = ConfigReader.read(saved);
        assertThat(read).isEqualTo(tiny.toBuilder().evolution(e -> e.generations(7)).build());
        assertThat(Files.readString(saved)).isEqualTo(ConfigWriter.toJsonString(read));
    }

    @Test
    void aConfigurationFillsTheDatasetWhichFollowsValidEdits() throws IOException {
        model.openConfiguration(copyOfSample("regular-cone-20.json"));
        ShownDataset first = ws.datasetProperty().get();
        assertThat(first).isNotNull();
        assertThat(first.dataset().split(Split.TRAIN).size()).isEqualTo(1000);

        ws.setup().trainProperty().set(120);
        assertThat(ws.datasetProperty().get().dataset().split(Split.TRAIN).size()).isEqualTo(120);

        ShownDataset edited = ws.datasetProperty().get();
        ws.setup().generationsProperty().set(3); // not a dataset key
        ws.setup().trainProperty().set(-1);      // invalid: the last valid dataset stays
        assertThat(ws.datasetProperty().get()).isSameAs(edited);
    }

    @Test
    void aNetShowsItselfWithADatasetOfItsJoint() {
        Path net = AppFixtures.samples().resolve("nets/irregular-shoulder.net.json");

        assertThat(model.open(net)).isTrue();
        assertThat(ws.netProperty().get().net().toJson()).isEqualTo(NetFile.read(net).toJson());
        assertThat(ws.netProperty().get().sourceFile()).contains(net);
        ShownDataset d = ws.datasetProperty().get();
        assertThat(d).isNotNull();
        assertThat(d.label()).contains("irregular-shoulder.net.json");
        assertThat(d.dataset().split(Split.TRAIN).size()).isEqualTo(1000); // DatasetSpec.DEFAULT
        assertThat(model.currentFileProperty().get()).isNull(); // the configuration is untouched
    }

    @Test
    void aNetOfTheShownJointKeepsTheDataset() throws IOException {
        model.openConfiguration(copyOfSample("regular-cone-20.json"));
        ws.setup().trainProperty().set(90);
        ShownDataset shown = ws.datasetProperty().get();

        model.openNet(AppFixtures.samples().resolve("nets/regular-cone-20.net.json"));

        assertThat(ws.datasetProperty().get()).isSameAs(shown);
    }

    /** File, Open dataset: the patterns of a dataset file, for the shown net's joint, as eval NET --data reads them. */
    @Test
    void aDatasetFileIsShownForTheNetsJoint() {
        Path csv = dir.resolve("patterns.csv");
        RunConfig c = ConfigReader.read(AppFixtures.sample("irregular-shoulder.json"));
        Dataset written = DatasetGenerator.generate(c.joint(), c.dataset().toBuilder().train(40).validation(20)
                .test(30).build());
        DatasetCsv.write(written, csv);
        model.newConfiguration();
        model.openNet(AppFixtures.samples().resolve("nets/irregular-shoulder.net.json"));

        assertThat(model.openDataset(csv)).isTrue();

        assertThat(ws.datasetProperty().get().dataset()).isEqualTo(written);
        assertThat(ws.datasetProperty().get().label()).isEqualTo("patterns.csv");
        assertThat(ws.datasetProperty().get().joint().limb()).isEqualTo(c.joint().limb()); // the net's, not New's Y
    }

    @Test
    void aDatasetFileNeedsAJoint() {
        ws.setup().coneRadiusDegProperty().set(-3);
        assertThat(model.openDataset(dir.resolve("patterns.csv"))).isFalse();
        assertThat(model.statusProperty().get()).endsWith("open a net or a valid configuration first: a dataset file"
                + " holds the patterns, not the joint they are for");
    }

    @Test
    void aRunDirectoryOpensItsConfigurationAsACopyWithItsDatasetAndBestNet() {
        Path run = dir.resolve("run");
        Workspace runner = new Workspace(UiThread.sameThread(), Background.inline());
        assertThat(runner.run().start(AppFixtures.tiny(2), run, 1)).isTrue();
        assertThat(runner.run().getState()).isEqualTo(RunState.COMPLETED);

        assertThat(model.open(run)).isTrue();

        assertThat(ws.setup().config()).contains(AppFixtures.tiny(2));
        assertThat(model.currentFileProperty().get()).isNull();
        assertThat(model.titleProperty().get()).isEqualTo("tiny-app — unsaved, run " + run);
        assertThat(ws.datasetProperty().get().dataset().split(Split.TRAIN).size())
                .isEqualTo(DatasetCsv.read(run.resolve(EvolutionRun.DATASET)).split(Split.TRAIN).size());
        assertThat(ws.netProperty().get().net().toJson())
                .isEqualTo(NetFile.read(run.resolve(EvolutionRun.BEST_NET)).toJson());

        // saving never writes into the run directory
        ws.setup().nameProperty().set("edited");
        dialogs.answer((Path) null);
        assertThat(model.save()).isFalse();
        assertThat(ConfigReader.read(run.resolve(EvolutionRun.CONFIG)).name()).isEqualTo("tiny-app");
    }

    @Test
    void badPathsGiveOneLineErrorsAndChangeNothing() throws IOException {
        Path good = copyOfSample("regular-cone-20.json");
        model.openConfiguration(good);
        Path noRun = Files.createDirectory(dir.resolve("empty"));
        Path array = Files.writeString(dir.resolve("array.json"), "[1, 2]");
        Path broken = Files.writeString(dir.resolve("broken.json"), "{\"name\": ");
        Path badKey = Files.writeString(dir.resolve("bad-key.json"),
                "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}, \"dataset\": {\"train\": -5}}");
        Path badNet = Files.writeString(dir.resolve("bad.net.json"), "{\"format\": \"evojoint-net\", \"version\": 9}");

        for (Path p : new Path[] {dir.resolve("missing.json"), noRun, array, broken, badKey, badNet}) {
            assertThat(model.open(p)).as(p.toString()).isFalse();
            assertThat(model.statusIsErrorProperty().get()).isTrue();
            assertThat(model.statusProperty().get()).as(p.toString()).contains(p.getFileName().toString())
                    .doesNotContain("\n").doesNotContain("Exception");
            assertThat(model.currentFileProperty().get()).isEqualTo(good);
        }
        assertThat(model.open(badKey)).isFalse();
        assertThat(model.statusProperty().get()).contains("dataset.train");
        assertThat(model.open(badNet)).isFalse();
        assertThat(model.statusProperty().get()).contains("version 9");
        assertThat(ws.netProperty().get()).isNull();
    }

    @Test
    void unsavedChangesAreSavedDiscardedOrKept() throws IOException {
        Path file = copyOfSample("regular-cone-20.json");
        Path other = copyOfSample("irregular-shoulder.json");
        model.openConfiguration(file);
        ws.setup().trainProperty().set(333);

        dialogs.answer(UnsavedChoice.CANCEL);
        assertThat(model.openConfiguration(other)).isFalse();
        assertThat(model.currentFileProperty().get()).isEqualTo(file);
        assertThat(ws.setup().trainProperty().get()).isEqualTo(333);
        assertThat(ConfigReader.read(file).dataset().train()).isEqualTo(1000);

        dialogs.answer(UnsavedChoice.SAVE);
        assertThat(model.openConfiguration(other)).isTrue();
        assertThat(ConfigReader.read(file).dataset().train()).isEqualTo(333);
        assertThat(model.currentFileProperty().get()).isEqualTo(other);

        ws.setup().trainProperty().set(444);
        dialogs.answer(UnsavedChoice.DISCARD);
        assertThat(model.newConfiguration()).isTrue();
        assertThat(ConfigReader.read(other).dataset().train()).isEqualTo(1000);
        assertThat(dialogs.asked).containsExactly("unsaved regular-cone-20", "unsaved regular-cone-20",
                "unsaved irregular-shoulder");
    }

    @Test
    void quittingAsksOnlyWhenDirtyAndASaveThatFailsKeepsTheWindow() throws IOException {
        assertThat(model.mayDiscardChanges()).isTrue(); // nothing edited: no question
        assertThat(dialogs.asked).isEmpty();

        model.newFromSample(AppFixtures.sample("regular-cone-20.json"));
        ws.setup().testProperty().set(50);
        dialogs.answer(UnsavedChoice.SAVE).answer((Path) null); // save, then cancel the file chooser
        assertThat(model.mayDiscardChanges()).isFalse();

        ws.setup().testProperty().set(-3); // invalid: cannot be saved
        dialogs.answer(UnsavedChoice.SAVE).answer(dir.resolve("x.json"));
        assertThat(model.mayDiscardChanges()).isFalse();
        assertThat(model.statusProperty().get()).contains("dataset.test");
        assertThat(dir.resolve("x.json")).doesNotExist();

        dialogs.answer(UnsavedChoice.DISCARD);
        assertThat(model.mayDiscardChanges()).isTrue();
    }

    @Test
    void theShownNetIsExportedAtomicallyAndReadsBack() throws IOException {
        assertThat(model.exportNet()).isFalse();
        assertThat(model.statusProperty().get()).startsWith("there is no net to export");
        assertThat(model.canExportProperty().get()).isFalse();

        Path net = AppFixtures.samples().resolve("nets/regular-cone-20.net.json");
        model.openNet(net);
        assertThat(model.canExportProperty().get()).isTrue();
        Path out = Files.createDirectories(dir.resolve("exports")).resolve("best.net.json");
        Files.writeString(out, "an older file");
        dialogs.answer(out);

        assertThat(model.exportNet()).isTrue();

        assertThat(NetFile.read(out).toJson()).isEqualTo(NetFile.read(net).toJson());
        try (Stream<Path> files = Files.list(out.getParent())) {
            assertThat(files).containsExactly(out); // no temporary left beside it
        }
        assertThat(model.exportNet(dir.resolve("exports"))).isFalse(); // a directory
        assertThat(model.statusProperty().get()).contains("is a directory");
    }

    @Test
    void recentFilesPersistMostRecentFirst() throws IOException {
        Path a = copyOfSample("regular-cone-20.json");
        Path b = AppFixtures.samples().resolve("nets/regular-cone-20.net.json");
        model.open(a);
        model.open(b);
        model.open(a);
        assertThat(model.recentFiles()).containsExactly(a.toAbsolutePath(), b.toAbsolutePath());

        MainViewModel later = AppFixtures.model(dir, new ScriptedDialogs());
        assertThat(later.recentFiles()).containsExactly(a.toAbsolutePath(), b.toAbsolutePath());
    }

    @Test
    void aRunStartsInTheDirectoryGivenOnlyFromAValidConfiguration() throws IOException {
        ws.setup().nameProperty().set("my cone");
        assertThat(model.defaultRunDirectory())
                .isEqualTo(dir.toAbsolutePath().resolve("runs/my-cone-20261214-213005"));

        ws.setup().trainProperty().set(0);
        assertThat(model.canStartProperty().get()).isFalse();
        assertThat(model.startRun()).isFalse();
        assertThat(model.statusProperty().get()).startsWith("the configuration is not valid: dataset.train");
        assertThat(dialogs.asked).isEmpty();

        dialogs.answer(UnsavedChoice.DISCARD);
        model.newConfiguration();
        Path tiny = dir.resolve("tiny.json");
        Files.writeString(tiny, ConfigWriter.toJsonString(AppFixtures.tiny(2)));
        model.openConfiguration(tiny);
        assertThat(model.canStartProperty().get()).isTrue();
        Path run = dir.resolve("runs/first");
        dialogs.answer(run);

        assertThat(model.startRun()).isTrue();

        assertThat(dialogs.asked).containsExactly("unsaved my cone", "run directory tiny-app-20261214-213005");
        assertThat(ws.run().getState()).isEqualTo(RunState.COMPLETED);
        assertThat(run.resolve(EvolutionRun.BEST_NET)).exists();
        assertThat(model.statusProperty().get()).isEqualTo("the run in " + run + " completed");
        assertThat(model.startRun(run)).isFalse(); // the directory is not empty: the run fails with the CLI's message
        assertThat(ws.run().getState()).isEqualTo(RunState.FAILED);
        assertThat(model.statusIsErrorProperty().get()).isTrue();
        assertThat(model.statusProperty().get()).startsWith("run: ").contains("not empty");
    }
}
