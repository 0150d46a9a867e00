package org.evojoint.gui.run;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigWriter;
import org.evojoint.config.RunConfig;
import org.evojoint.evolution.Generation;
import org.evojoint.evolution.Member;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.gui.shown.ShownMember;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.netfile.NetFile;

/**
 * A row of the population table as the other views take it: the member with its genome layout (genome grid,
 * network graph) and its network as a net file (3D view, export), built as {@code EvolutionRun} builds
 * {@code best-net.json}: the run's target, input mode, limb axis and constraint, with a provenance naming the
 * generation, the rank and the fitness.
 */
final class MemberExport {

    private static final JsonNodeFactory F = JsonNodeFactory.instance;

    private MemberExport() {
    }

    /** The member of {@code g} that {@code row} shows; {@code row} must be one of {@code g}'s rows. */
    static ShownMember member(RunConfig config, Generation g, MemberRow row) {
        return new ShownMember(find(g, row), layout(config), g.number(), row.rank());
    }

    /** The network of {@code row}'s member as a net file, labelled as {@link ShownMember#label()}. */
    static ShownNet net(RunConfig config, Generation g, MemberRow row) {
        Member m = find(g, row);
        ObjectNode p = F.objectNode();
        p.put("createdBy", "evojoint gui");
        p.set("config", ConfigWriter.toJson(config));
        p.put("evolutionSeed", config.evolution().seed());
        p.put("generation", g.number());
        p.put("rank", row.rank());
        p.put("fitness", m.fitness());
        ObjectNode validation = p.putObject("validation");
        validation.put("sse", m.validationSse());
        validation.put("mse", m.validationMse());
        NetFile net = new NetFile(m.network(), config.dataset().target(), config.dataset().targetHemisphere(),
                config.dataset().inputMode(), config.limbAxis(), config.constraint(), p);
        return new ShownNet(net, "generation " + g.number() + ", rank " + row.rank(), null);
    }

    /** The layout of every genome of a run of {@code config} (4 inputs, 4 outputs), as the run builds it. */
    static GenomeLayout layout(RunConfig config) {
        return EvolutionRun.genomeLayout(config);
    }

    private static Member find(Generation g, MemberRow row) {
        if (row.index() >= g.members().size() || g.members().get(row.index()).index() != row.index()) {
            throw new IllegalArgumentException("row " + row.rank() + " is not a member of generation " + g.number());
        }
        return g.members().get(row.index());
    }
}
