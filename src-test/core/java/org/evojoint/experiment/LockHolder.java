package org.evojoint.experiment;

import java.nio.file.Path;

/**
 * A separate process for the lock tests: takes the lock of the directory named by its argument, prints
 * "locked", and holds it until its standard input closes.
 */
public final class LockHolder {

    private LockHolder() {
    }

    public static void main(String[] args) throws Exception {
        try (RunLock lock = RunLock.acquire(Path.of(args[0]))) {
            System.out.println("locked");
            System.out.flush();
            while (System.in.read() >= 0) {
                // wait for the parent to close our input
            }
        }
    }
}
