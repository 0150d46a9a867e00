#!/usr/bin/env bash
# Copies what a report needs from a sweep directory into a reduced copy meant to be committed:
#
#   scripts/results-export.sh SWEEP_DIR OUT
#
# OUT gets sweep.json, cells.json, cells.csv, and per complete cell config.json, summary.json, generations.csv
# and best-net.json (not dataset.csv, checkpoint.json or local/: the datasets are regenerated from config.json),
# plus timings.csv (id, threads, seconds) from local/timings/. OUT is replaced as a whole (built beside it, then
# moved), so an interrupted export leaves the previous copy.
set -euo pipefail
if [ $# -ne 2 ]; then echo "usage: scripts/results-export.sh SWEEP_DIR OUT" >&2; exit 2; fi
src="$1"; out="$2"
[ -f "$src/sweep.json" ] && [ -f "$src/cells.json" ] || { echo "results-export: $src is no sweep directory" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
tmp="$(mktemp -d "$(dirname "$out")/.export.XXXXXX")"
chmod 755 "$tmp"
trap 'rm -rf "$tmp"' EXIT
cp "$src/sweep.json" "$src/cells.json" "$src/cells.csv" "$tmp/"
python3 - "$src" "$tmp" <<'EOF'
import csv, json, os, shutil, sys

src, out = sys.argv[1], sys.argv[2]
with open(os.path.join(src, "cells.csv")) as f:
    cells = [r for r in csv.DictReader(f) if r["status"] == "complete"]
rows = []
for c in cells:
    d = os.path.join(out, c["dir"])
    os.makedirs(d)
    for name in ("config.json", "summary.json", "generations.csv", "best-net.json"):
        shutil.copy2(os.path.join(src, c["dir"], name), os.path.join(d, name))
    t = os.path.join(src, "local", "timings", c["id"] + ".json")
    if os.path.isfile(t):
        with open(t) as f:
            j = json.load(f)
        rows.append((c["id"], j["threads"], "%.1f" % j["seconds"]))
with open(os.path.join(out, "timings.csv"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(("id", "threads", "seconds"))
    w.writerows(rows)
EOF
if [ -e "$out" ]; then
  old="$(mktemp -d "$(dirname "$out")/.old.XXXXXX")"
  mv "$out" "$old/"
  mv "$tmp" "$out"
  rm -rf "$old"
else
  mv "$tmp" "$out"
fi
trap - EXIT
echo "results-export: $src -> $out" >&2
