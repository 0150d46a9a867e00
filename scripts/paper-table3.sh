#!/usr/bin/env bash
# The paper's Table III in the faithful profile (samples/paper/): evolves each of its two configurations with
# evolution seeds 1 to 5 (the paper repeats every experiment five times) and prints a Table III-like table from
# the runs' summary.json files: min, max and average of the test MSE, the hidden nodes, the mean endpoint
# (Pythagorean) error and the mean 4-D quaternion distance, beside the paper's figures.
#
#   scripts/paper-table3.sh [OUT]     (OUT defaults to runs/paper-table3)
#
# SEEDS="1 2" limits the repeats, THREADS=N sets each run's worker threads (results do not depend on it).
# A run whose summary.json exists is not run again, so an interrupted table continues where it stopped;
# a run directory without one is started afresh (--force). Each run takes one to two minutes on two cores.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-runs/paper-table3}"
seeds="${SEEDS:-1 2 3 4 5}"
threads="${THREADS:-2}"
samples=(table3-regular table3-irregular)

for sample in "${samples[@]}"; do
  for seed in $seeds; do
    dir="$out/$sample/seed-$seed"
    if [ -f "$dir/summary.json" ]; then
      continue
    fi
    echo "paper-table3: $sample, seed $seed -> $dir" >&2
    mkdir -p "$dir"
    "$here/evojoint" evolve "$here/samples/paper/$sample.json" --out "$dir" --seed "$seed" \
      --threads "$threads" --quiet --force >/dev/null
  done
done

python3 - "$out" "${samples[@]}" <<'EOF'
import json, os, sys

out, samples = sys.argv[1], sys.argv[2:]
# Table III of the paper: (min MSE, max MSE, average MSE, average hidden nodes, average Pythagorean error).
# The irregular row's "min" 9.41E-03 is printed as the paper prints it (larger than its max and average).
paper = {"table3-regular": ("4.79e-5", "7.86e-4", "3.31e-4", "16", "0.0197"),
         "table3-irregular": ("9.41e-3", "1.41e-3", "1.24e-3", "18.4", "0.0430")}

def stats(xs, fmt):
    return " / ".join(fmt % v for v in (min(xs), max(xs), sum(xs) / len(xs)))

print("| experiment | runs | test MSE min / max / avg | hidden nodes min / max / avg "
      "| mean Pythagorean error min / max / avg | mean 4-D distance min / max / avg |")
print("|---|---|---|---|---|---|")
for sample in samples:
    runs = []
    base = os.path.join(out, sample)
    for d in sorted(os.listdir(base)) if os.path.isdir(base) else []:
        f = os.path.join(base, d, "summary.json")
        if os.path.isfile(f):
            with open(f) as fh:
                runs.append(json.load(fh))
    if runs:
        test = [r["metrics"]["test"] for r in runs]
        seeds = ",".join(str(r["evolutionSeed"]) for r in runs)
        print("| %s (evojoint) | seeds %s | %s | %s | %s | %s |" % (
            sample, seeds, stats([t["mse"] for t in test], "%.3g"),
            stats([r["network"]["hidden"] for r in runs], "%.3g"),
            stats([t["meanPythagorean"] for t in test], "%.4f"),
            stats([t["meanDistance4d"] for t in test], "%.4f")))
    p = paper[sample]
    print("| %s (paper) | 5 | %s / %s / %s | avg %s | avg %s | not given |" % ((sample,) + p))
EOF
