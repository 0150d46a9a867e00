#!/usr/bin/env bash
# Makes a sweep directory from a study's reduced copy in results/, so that `evojoint sweep` continues the study
# where the copy stops instead of running its complete cells again:
#
#   scripts/results-resume.sh results/STUDY SWEEP_DIR
#   ./evojoint sweep samples/sweeps/STUDY.json --out SWEEP_DIR --breadth-first     # runs only the cells left
#   scripts/results-export.sh SWEEP_DIR results/STUDY                             # the copy, grown
#
# SWEEP_DIR gets the copy's sweep.json, index and complete cells (a complete cell is one whose summary.json and
# best-net.json are there, what the sweep skips), and local/timings/ rebuilt from timings.csv, so that exporting
# again keeps the earlier cells' times. The copy's report/ is left out. SWEEP_DIR must not exist: nothing is
# overwritten. The sweep refuses the directory if its sweep file no longer resolves to the copy's sweep.json.
set -euo pipefail
if [ $# -ne 2 ]; then echo "usage: scripts/results-resume.sh results/STUDY SWEEP_DIR" >&2; exit 2; fi
src="$1"; out="$2"
[ -f "$src/sweep.json" ] && [ -f "$src/cells.json" ] || { echo "results-resume: $src is no study copy" >&2; exit 1; }
[ -e "$out" ] && { echo "results-resume: $out exists; give a new directory" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
tmp="$(mktemp -d "$(dirname "$out")/.resume.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
cp "$src/sweep.json" "$src/cells.json" "$src/cells.csv" "$tmp/"
[ -d "$src/cells" ] && cp -r "$src/cells" "$tmp/cells"
mkdir -p "$tmp/local/timings"
if [ -f "$src/timings.csv" ]; then
  python3 - "$src/timings.csv" "$tmp/local/timings" <<'PY'
import csv, os, sys
with open(sys.argv[1]) as f:
    for r in csv.DictReader(f):
        with open(os.path.join(sys.argv[2], r["id"] + ".json"), "w") as t:
            t.write('{"id": "%s", "threads": %d, "seconds": %s}\n' % (r["id"], int(r["threads"]), r["seconds"]))
PY
fi
mv "$tmp" "$out"
trap - EXIT
echo "results-resume: $src -> $out ($(ls "$out/local/timings" | wc -l) timings)" >&2
