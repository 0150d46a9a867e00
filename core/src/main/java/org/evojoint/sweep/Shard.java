package org.evojoint.sweep;

import java.util.Map;

/**
 * One deterministic slice of a sweep's cells: shard {@code index} of {@code count} (1-based) holds the cells whose
 * 0-based index {@code i} has {@code i mod count == index - 1}. Dealing cells out in turn, rather than in
 * contiguous blocks, gives every shard a share of every varied value, so that shards of a sweep over the radius
 * (whose cost grows with it) take about equally long.
 *
 * @param index 1-based, at most {@code count}
 * @param count at least 1
 */
public record Shard(int index, int count) {

    /** The whole sweep. */
    public static final Shard ALL = new Shard(1, 1);

    public Shard {
        if (count < 1 || index < 1 || index > count) {
            throw new SweepException("a shard is I/N with 1 <= I <= N, got " + index + "/" + count);
        }
    }

    /** Whether the cell of 0-based index {@code cell} is in this shard. */
    public boolean contains(int cell) {
        return cell % count == index - 1;
    }

    /** {@code "I/N"}, as {@link #parse} reads it. */
    @Override
    public String toString() {
        return index + "/" + count;
    }

    /** Reads {@code "I/N"} (1-based {@code I}). */
    public static Shard parse(String spec) {
        String s = spec.trim();
        int slash = s.indexOf('/');
        if (slash < 0 || !s.substring(0, slash).matches("[0-9]{1,9}") || !s.substring(slash + 1).matches("[0-9]{1,9}")) {
            throw new SweepException("a shard is I/N with 1 <= I <= N (for example 2/4), got \"" + spec + "\"");
        }
        return new Shard(Integer.parseInt(s.substring(0, slash)), Integer.parseInt(s.substring(slash + 1)));
    }

    /**
     * The shard of a SLURM array task, or null outside one: {@code SLURM_ARRAY_TASK_ID} counted from
     * {@code SLURM_ARRAY_TASK_MIN} (so that {@code --array=0-3} and {@code --array=1-4} both give shards 1 to 4),
     * of {@code countOption} shards when given, else {@code SLURM_ARRAY_TASK_COUNT}.
     */
    public static Shard fromSlurm(Map<String, String> env, Integer countOption) {
        String id = env.get("SLURM_ARRAY_TASK_ID");
        if (id == null || id.isBlank()) {
            return null;
        }
        long task = number(id, "SLURM_ARRAY_TASK_ID");
        String min = env.get("SLURM_ARRAY_TASK_MIN");
        long first = min == null || min.isBlank() ? 1 : number(min, "SLURM_ARRAY_TASK_MIN");
        long count;
        if (countOption != null) {
            count = countOption;
        } else {
            String c = env.get("SLURM_ARRAY_TASK_COUNT");
            if (c == null || c.isBlank()) {
                throw new SweepException("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not; give the"
                        + " number of shards with --shard-count N");
            }
            count = number(c, "SLURM_ARRAY_TASK_COUNT");
        }
        long index = task - first + 1;
        if (count < 1 || count > Integer.MAX_VALUE || index < 1 || index > count) {
            throw new SweepException("SLURM array task " + task + " (first task " + first + ") is not one of "
                    + count + " shards");
        }
        return new Shard((int) index, (int) count);
    }

    private static long number(String v, String name) {
        if (!v.trim().matches("-?[0-9]{1,18}")) {
            throw new SweepException(name + " must be an integer, got \"" + v + "\"");
        }
        return Long.parseLong(v.trim());
    }
}
