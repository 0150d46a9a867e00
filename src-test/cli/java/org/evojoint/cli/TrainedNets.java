package org.evojoint.cli;

import java.nio.file.Path;
import java.util.OptionalDouble;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.TargetKind;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;
import org.evojoint.training.TrainingResult;
import org.evojoint.training.WeightInit;

/**
 * Real network files for the eval and correct tests: a 4-3-4 layered network (logistic hidden, identity outputs)
 * trained briefly with RPROP on a small dataset of the regular 20-degree cone sample, and that dataset's CSV.
 */
final class TrainedNets {

    static final int TRAIN = 200, VALIDATION = 60, TEST = 90;

    /**
     * @param net  the network file
     * @param csv  the dataset it was trained on, all three splits
     * @param file the network file as written
     * @param data the dataset as written
     */
    record Fixture(Path net, Path csv, NetFile file, Dataset data) {
    }

    private TrainedNets() {
    }

    static Fixture write(Path dir, TargetKind target) {
        return write(dir, target, VALIDATION);
    }

    static Fixture write(Path dir, TargetKind target, int validation) {
        RunConfig rc = ConfigReader.read(CliRun.sample(CliRun.REGULAR));
        DatasetSpec d = rc.dataset();
        DatasetSpec small = new DatasetSpec(d.sampler(), TRAIN, validation, TEST, d.hemisphere(), target,
                OptionalDouble.empty(), d.seed());
        Dataset data = DatasetGenerator.generate(rc.joint(), small);
        Topology t = Topology.layered(4, 3, 4, Activation.LOGISTIC, Activation.IDENTITY);
        double[] initial = WeightInit.initialize(t, WeightInit.UNIFORM, 0.1, Rng.seeded(42));
        TrainingResult trained = TrainingConfig.DEFAULT.trainer().train(t, initial, data.train(), 100, 0.1);
        NetFile file = new NetFile(Network.of(t, trained.params()), target, rc.limbAxis(), rc.constraint(), null);
        String name = target.label() + "-" + validation;
        Path net = dir.resolve(name + ".json"), csv = dir.resolve(name + ".csv");
        file.write(net);
        DatasetCsv.write(data, csv);
        return new Fixture(net, csv, file, data);
    }
}
