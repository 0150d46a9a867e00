package org.evojoint.gui.shown;

import java.nio.file.Path;
import java.util.Objects;
import java.util.Optional;

import org.evojoint.netfile.NetFile;

/**
 * The network the views show and export: the selected member of a run, the best net of a run directory, or a net
 * file opened from disk.
 *
 * @param net    the network with its joint, target kind and input mode, exactly as a net file holds it
 * @param label  where it comes from, for titles ("generation 12, rank 1", "best-net.json")
 * @param source the file it was read from, or null when it exists only in memory
 */
public record ShownNet(NetFile net, String label, Path source) {

    public ShownNet {
        Objects.requireNonNull(net, "net");
        Objects.requireNonNull(label, "label");
    }

    /** The file it was read from, if any. */
    public Optional<Path> sourceFile() {
        return Optional.ofNullable(source);
    }
}
