package org.evojoint.gui.setup.view;

import javafx.scene.control.Button;
import javafx.scene.control.CheckBox;
import javafx.scene.control.TextField;
import javafx.scene.control.TitledPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Priority;

import org.evojoint.gui.setup.EvolutionFields;
import org.evojoint.gui.setup.SetupViewModel;
import org.evojoint.gui.setup.TextValues;
import org.evojoint.gui.setup.TrainingFields;
import org.evojoint.config.Connectivity;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.network.Activation;
import org.evojoint.training.RpropVariant;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.WeightInit;

/** The setup form's sections other than the constraint: one row per key, in the order of the docs' tables. */
final class SetupSections {

    private SetupSections() {
    }

    static TitledPane general(SetupViewModel m) {
        FormRows f = new FormRows(m);
        f.text("name", "Name", m.nameProperty());
        f.textArea("description", "Description", m.descriptionProperty());
        f.direction("limb.axis", "Limb axis", m.limbAxisProperty());
        return pane("Run and limb", "section-general", f);
    }

    static TitledPane dataset(SetupViewModel m) {
        FormRows f = new FormRows(m);
        f.choice("dataset.sampler", "Sampler", m.dataset().samplerKindProperty(), SamplerSpec.Kind.values());
        TextField min = new TextField(TextValues.format(m.dataset().twistMinDegProperty().get()));
        TextField max = new TextField(TextValues.format(m.dataset().twistMaxDegProperty().get()));
        min.setId("dataset-twistRangeDeg-min");
        max.setId("dataset-twistRangeDeg-max");
        FormRows.commitOnLeave(min, () -> m.commitNumber("dataset.twistRangeDeg", min.getText(),
                m.dataset().twistMinDegProperty()));
        FormRows.commitOnLeave(max, () -> m.commitNumber("dataset.twistRangeDeg", max.getText(),
                m.dataset().twistMaxDegProperty()));
        m.dataset().twistMinDegProperty().addListener((o, a, b) -> min.setText(TextValues.format(b.doubleValue())));
        m.dataset().twistMaxDegProperty().addListener((o, a, b) -> max.setText(TextValues.format(b.doubleValue())));
        m.replacedProperty().addListener((o, a, b) -> {
            min.setText(TextValues.format(m.dataset().twistMinDegProperty().get()));
            max.setText(TextValues.format(m.dataset().twistMaxDegProperty().get()));
        });
        HBox twist = new HBox(6, min, new javafx.scene.control.Label("to"), max);
        twist.setAlignment(javafx.geometry.Pos.CENTER_LEFT);
        HBox.setHgrow(min, Priority.ALWAYS);
        HBox.setHgrow(max, Priority.ALWAYS);
        twist.disableProperty().bind(m.dataset().samplerKindProperty().isNotEqualTo(SamplerSpec.Kind.SWING_TWIST));
        f.custom("dataset.twistRangeDeg", "Twist range (deg)", twist, min, max);
        f.number("dataset.swingSpan", "Swing span (x extent)", m.dataset().swingSpanProperty()).disableProperty()
                .bind(m.dataset().samplerKindProperty().isNotEqualTo(SamplerSpec.Kind.PAPER));
        f.integer("dataset.train", "Training patterns", m.trainProperty());
        f.integer("dataset.validation", "Validation patterns", m.validationProperty());
        f.integer("dataset.test", "Test patterns", m.testProperty());
        f.choice("dataset.hemisphere", "Hemisphere", m.hemisphereProperty(), HemisphereMode.values());
        f.choice("dataset.target", "Target", m.targetProperty(), TargetKind.values());
        f.choice("dataset.targetHemisphere", "Target hemisphere", m.dataset().targetHemisphereProperty(),
                TargetHemisphere.values());
        f.choice("dataset.inputMode", "Input mode", m.inputModeProperty(), InputMode.values());
        f.optionalNumber("dataset.invalidShare", "Invalid share", m.invalidShareProperty(),
                "none: as sampled (no balancing)");
        f.optionalNumber("dataset.boundaryShare", "Boundary share (train)", m.dataset().boundaryShareProperty(),
                "none: as sampled");
        f.number("dataset.boundaryBandDeg", "Boundary band (deg)", m.dataset().boundaryBandDegProperty())
                .disableProperty().bind(m.dataset().boundaryShareProperty().isNull());
        f.longInteger("dataset.seed", "Seed", m.datasetSeedProperty());
        f.wide(reset("reset-dataset", "Reset to the defaults", m::resetDataset));
        return pane("Dataset", "section-dataset", f);
    }

    static TitledPane evolution(SetupViewModel m) {
        EvolutionFields e = m.evolution();
        FormRows f = new FormRows(m);
        f.integer("evolution.generations", "Generations", e.generationsProperty());
        f.integer("evolution.population", "Population", e.populationProperty());
        f.integer("evolution.maxHidden", "Max hidden nodes", e.maxHiddenProperty());
        f.choice("evolution.connectivity", "Connectivity", e.connectivityProperty(), Connectivity.values());
        f.integer("evolution.hiddenLayers", "Hidden layers", e.hiddenLayersProperty());
        f.check("evolution.evolveLinks", "Evolve links", e.evolveLinksProperty());
        f.check("evolution.evolveHidden", "Evolve hidden nodes", e.evolveHiddenProperty());
        f.check("evolution.evolveEpochs", "Evolve epochs", e.evolveEpochsProperty());
        f.check("evolution.evolveInitialStep", "Evolve initial step", e.evolveInitialStepProperty());
        f.check("evolution.evolveActivations", "Evolve activations", e.evolveActivationsProperty());
        f.check("evolution.evolveTemplates", "Evolve templates", e.evolveTemplatesProperty());
        HBox templates = new HBox(12);
        for (Activation a : Activation.values()) {
            CheckBox c = new CheckBox(a.label());
            c.setId("evolution-activations-" + a.label());
            c.setSelected(e.activations().contains(a));
            // ticking a template appends it, so the file keeps the order the user chose
            c.selectedProperty().addListener((o, was, is) -> {
                if (is && !e.activations().contains(a)) {
                    e.activations().add(a);
                } else if (!is) {
                    e.activations().remove(a);
                }
            });
            e.activations().addListener((javafx.beans.Observable x) -> c.setSelected(e.activations().contains(a)));
            templates.getChildren().add(c);
        }
        f.custom("evolution.activations", "Activation templates", templates, templates);
        f.choice("evolution.hiddenActivation", "Hidden activation", e.hiddenActivationProperty(),
                Activation.values());
        f.choice("evolution.outputActivation", "Output activation", e.outputActivationProperty(),
                Activation.values());
        f.number("evolution.regularizationWeight", "Regularisation a2", e.regularizationWeightProperty());
        f.integer("evolution.tournamentSize", "Tournament size", e.tournamentSizeProperty());
        f.number("evolution.winProbability", "Win probability", e.winProbabilityProperty());
        f.number("evolution.crossoverRate", "Crossover rate", e.crossoverRateProperty());
        f.optionalNumber("evolution.mutationRate", "Mutation rate", e.mutationRateProperty(),
                "none: 1 / genome length");
        f.integer("evolution.elitism", "Elitism", e.elitismProperty());
        f.check("evolution.lamarckian", "Lamarckian", e.lamarckianProperty());
        f.number("evolution.initialDensity", "Initial density", e.initialDensityProperty());
        f.integer("evolution.minEpochs", "Min epochs", e.minEpochsProperty());
        f.integer("evolution.epochBits", "Epoch bits", e.epochBitsProperty());
        f.longInteger("evolution.seed", "Seed", e.seedProperty());
        f.wide(reset("reset-evolution", "Reset to Table I defaults", m::resetEvolution));
        return pane("Evolution", "section-evolution", f);
    }

    static TitledPane training(SetupViewModel m) {
        TrainingFields t = m.training();
        FormRows f = new FormRows(m);
        f.choice("training.algorithm", "Algorithm", t.algorithmProperty(), RpropVariant.values());
        f.number("training.etaPlus", "eta+", t.etaPlusProperty());
        f.number("training.etaMinus", "eta-", t.etaMinusProperty());
        f.number("training.initialStep", "Initial step", t.initialStepProperty());
        f.number("training.minStep", "Min step", t.minStepProperty());
        f.number("training.maxStep", "Max step", t.maxStepProperty());
        f.integer("training.maxEpochs", "Max epochs", t.maxEpochsProperty());
        f.number("training.stopError", "Stop error", t.stopErrorProperty());
        f.choice("training.stopMeasure", "Stop measure", t.stopMeasureProperty(), StopMeasure.values());
        f.choice("training.weightInit", "Weight init", t.weightInitProperty(), WeightInit.values());
        f.number("training.initRange", "Init range", t.initRangeProperty());
        f.integer("training.hidden", "Hidden (train)", t.hiddenProperty());
        f.optionalNumber("training.deadZone.percentile", "Dead zone percentile", t.deadZonePercentileProperty(),
                "none: no dead zone");
        f.number("training.deadZone.ratio", "Dead zone ratio", t.deadZoneRatioProperty())
                .disableProperty().bind(t.deadZonePercentileProperty().isNull());
        f.integer("training.deadZone.validPatterns", "Dead zone valid patterns", t.deadZoneValidPatternsProperty())
                .disableProperty().bind(t.deadZonePercentileProperty().isNull());
        f.wide(reset("reset-training", "Reset to Table I defaults", m::resetTraining));
        return pane("Training", "section-training", f);
    }

    static TitledPane pane(String title, String id, FormRows rows) {
        TitledPane p = new TitledPane(title, rows.grid());
        p.setId(id);
        return p;
    }

    private static Button reset(String id, String text, Runnable action) {
        Button b = new Button(text);
        b.setId(id);
        b.setOnAction(e -> action.run());
        return b;
    }
}
