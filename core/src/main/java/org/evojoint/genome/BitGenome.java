package org.evojoint.genome;

import java.util.Arrays;

/**
 * An immutable bit string: the linearised genome. Bits are numbered from 0; {@link #toString()} writes them
 * in that order as '0'/'1' characters (the checkpoint format), and {@link #parse} reads that back.
 */
public final class BitGenome {

    private final int length;
    private final long[] words;

    private BitGenome(int length, long[] words) {
        this.length = length;
        this.words = words;
    }

    public static BitGenome zeros(int length) {
        return new BitGenome(length, new long[(length + 63) >>> 6]);
    }

    public static BitGenome parse(String bits) {
        long[] w = new long[(bits.length() + 63) >>> 6];
        for (int i = 0; i < bits.length(); i++) {
            char c = bits.charAt(i);
            if (c == '1') {
                w[i >>> 6] |= 1L << (i & 63);
            } else if (c != '0') {
                throw new IllegalArgumentException("a genome is a string of 0 and 1, found '" + c + "' at " + i);
            }
        }
        return new BitGenome(bits.length(), w);
    }

    public int length() {
        return length;
    }

    public boolean get(int i) {
        if (i < 0 || i >= length) {
            throw new IndexOutOfBoundsException("bit " + i + " of a " + length + "-bit genome");
        }
        return (words[i >>> 6] >>> (i & 63) & 1) != 0;
    }

    /** The unsigned integer in bits {@code [from, from + count)}, most significant bit first. */
    public int bits(int from, int count) {
        int v = 0;
        for (int i = 0; i < count; i++) {
            v = (v << 1) | (get(from + i) ? 1 : 0);
        }
        return v;
    }

    public int cardinality() {
        int c = 0;
        for (long w : words) {
            c += Long.bitCount(w);
        }
        return c;
    }

    /** Number of differing bits. */
    public int distance(BitGenome o) {
        int d = 0;
        for (int i = 0; i < words.length; i++) {
            d += Long.bitCount(words[i] ^ o.words[i]);
        }
        return d;
    }

    public Builder toBuilder() {
        return new Builder(length, words.clone());
    }

    public static Builder builder(int length) {
        return new Builder(length, new long[(length + 63) >>> 6]);
    }

    /** A mutable bit string that builds a {@link BitGenome}. */
    public static final class Builder {
        private final int length;
        private final long[] words;

        private Builder(int length, long[] words) {
            this.length = length;
            this.words = words;
        }

        public int length() {
            return length;
        }

        public boolean get(int i) {
            return (words[i >>> 6] >>> (i & 63) & 1) != 0;
        }

        public Builder set(int i, boolean v) {
            if (i < 0 || i >= length) {
                throw new IndexOutOfBoundsException("bit " + i + " of a " + length + "-bit genome");
            }
            if (v) {
                words[i >>> 6] |= 1L << (i & 63);
            } else {
                words[i >>> 6] &= ~(1L << (i & 63));
            }
            return this;
        }

        public Builder flip(int i) {
            return set(i, !get(i));
        }

        /** Writes {@code value} into bits {@code [from, from + count)}, most significant bit first. */
        public Builder setBits(int from, int count, int value) {
            for (int i = 0; i < count; i++) {
                set(from + i, (value >>> (count - 1 - i) & 1) != 0);
            }
            return this;
        }

        public BitGenome build() {
            return new BitGenome(length, words.clone());
        }
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof BitGenome && ((BitGenome) o).length == length && Arrays.equals(((BitGenome) o).words, words);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(words) * 31 + length;
    }

    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder(length);
        for (int i = 0; i < length; i++) {
            sb.append(get(i) ? '1' : '0');
        }
        return sb.toString();
    }
}
