#!/usr/bin/env bash
# Regenerates docs/results.md from the committed study outputs in results/, and, with --run, the outputs too.
#
#   scripts/results.sh            report on results/<study>/ and rebuild docs/results.md (a minute or two)
#   scripts/results.sh --run      first run (or resume) every study sweep of samples/sweeps/ into runs/study/
#                                 (a study without runs/study/<study> continues from its copy in results/:
#                                 scripts/results-resume.sh)
#                                 (breadth-first: repeat 1 of every combination, then repeat 2, ...),
#                                 then copy each sweep's results into results/<study>/ (hours: docs/results.md
#                                 says how many)
#
# SHARDS=N with --run runs each sweep as N shards under GNU parallel, one worker thread each, in one directory
# (the cells and so the results are the same as unsharded: docs/sweeps.md); THREADS=N sets the worker threads of
# an unsharded run (default: all cores). STUDIES="alignment radius" limits the studies.
#
# results/<study>/ is a reduced copy of the sweep directory: sweep.json, cells.json, cells.csv and, per complete
# cell, config.json, summary.json, generations.csv and best-net.json (what `evojoint report` reads; the datasets
# are regenerated from config.json), plus timings.csv, the wall time of each cell as the session that completed
# it measured it (not a result: it depends on the machine and its load).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
studies="${STUDIES:-table3-regular table3-irregular alignment radius family-baseline ablation lamarckian family capacity direction family-direction capacity-direction}"
run=false
if [ "${1:-}" = "--run" ]; then run=true; shift; fi
if [ $# -gt 0 ]; then echo "usage: scripts/results.sh [--run]" >&2; exit 2; fi

if $run; then
  for s in $studies; do
    out="runs/study/$s"
    if [ ! -e "$out" ] && [ -f "results/$s/sweep.json" ]; then
      scripts/results-resume.sh "results/$s" "$out"   # continue from the committed copy, not from nothing
    fi
    echo "results: sweep $s -> $out" >&2
    if [ -n "${SHARDS:-}" ]; then
      command -v parallel >/dev/null || { echo "results: SHARDS needs GNU parallel" >&2; exit 1; }
      ./evojoint --version >/dev/null   # build once before the shards start
      seq 1 "$SHARDS" | parallel --will-cite --halt now,fail=1 ./evojoint sweep "samples/sweeps/$s.json" \
        --out "$out" --shard "{}/$SHARDS" --threads 1 --breadth-first --quiet
    else
      ./evojoint sweep "samples/sweeps/$s.json" --out "$out" ${THREADS:+--threads "$THREADS"} --breadth-first --quiet
    fi
    scripts/results-export.sh "$out" "results/$s"
  done
fi

# Fig. 5 (error against position) for Table III's two rows only: the other studies' first combinations add nothing
declare -A FIG5=([alignment]="--fig5-cells 0" [radius]="--fig5-cells 0" [family-baseline]="--fig5-cells 3" [ablation]="--fig5-cells 0"
              [lamarckian]="--fig5-cells 0" [family]="--fig5-cells 3" [capacity]="--fig5-cells 0" [direction]="--fig5-cells 0"
              [family-direction]="--fig5-cells 0" [capacity-direction]="--fig5-cells 0")
# a study run with another's seeds, paired with it cell by cell (report --baseline)
declare -A BASELINE=([family-direction]="--baseline results/family"
                   [capacity-direction]="--baseline results/family-direction")
for s in $studies; do
  [ -f "results/$s/cells.json" ] || { echo "results: results/$s holds no study (run scripts/results.sh --run)" >&2; exit 1; }
  ./evojoint report "results/$s" --out "results/$s/report" --formats png ${FIG5[$s]:-} ${BASELINE[$s]:-} >/dev/null
done

python3 - "docs/results.template.md" "docs/results.md" $studies <<'EOF'
import csv, json, os, re, sys

template, target, studies = sys.argv[1], sys.argv[2], sys.argv[3:]

def timing(study):
    """Cells, their summed wall time and the threads, from results/<study>/timings.csv."""
    path = os.path.join("results", study, "timings.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    secs = sum(float(r["seconds"]) for r in rows)
    threads = sorted({r["threads"] for r in rows})
    return len(rows), secs, "/".join(threads)

def hm(secs):
    m = round(secs / 60)
    return "%d h %02d min" % (m // 60, m % 60) if m >= 60 else "%d min" % m

def include(m):
    path = m.group(1).strip()
    with open(path) as f:
        text = f.read().rstrip("\n")
    # links inside an included report are relative to its directory; rebase them on docs/
    base = os.path.relpath(os.path.dirname(path), "docs")
    return re.sub(r"\]\((?!https?:|#|/)([^)]+)\)", lambda l: "](%s/%s)" % (base, l.group(1)), text)

def timings_table(_):
    lines = ["| study | cells | wall time, summed over cells | threads per cell |", "|---|---|---|---|"]
    total = 0.0
    for s in studies:
        n, secs, threads = timing(s)
        total += secs
        lines.append("| %s | %d | %s | %s |" % (s, n, hm(secs), threads))
    lines.append("| all | | %s | |" % hm(total))
    return "\n".join(lines)

with open(template) as f:
    text = f.read()
text = re.sub(r"<!-- include: ([^>]+) -->", include, text)
text = re.sub(r"<!-- timings -->", timings_table, text)
header = ("<!-- Generated by scripts/results.sh from docs/results.template.md and results/; edit those, not"
          " this file. -->\n")
tmp = target + ".tmp"
with open(tmp, "w") as f:
    f.write(header + text)
os.replace(tmp, target)
EOF
echo "results: docs/results.md regenerated" >&2
