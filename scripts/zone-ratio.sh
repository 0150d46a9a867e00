#!/usr/bin/env bash
# The valid-poses table of a study with every run's dead zone calibrated again at another end-to-start ratio, to
# compare with the study's own report (docs/valid-poses.md, "The zone's ratio"):
#
#   scripts/zone-ratio.sh results/STUDY RATIO OUT
#
# OUT gets a copy of the study (results/STUDY as results-export.sh writes it) whose best-net.json files are
# re-calibrated with `evojoint calibrate --ratio RATIO` (the default percentile, on the sample the net's provenance
# draws, as "deadZone": {} does in a run), and OUT/report/ the study's report on those nets, whose valid-poses.csv
# then sits beside results/STUDY/report/valid-poses.csv. Nothing under results/ is changed. OUT must not exist.
set -euo pipefail
if [ $# -ne 3 ]; then echo "usage: scripts/zone-ratio.sh results/STUDY RATIO OUT" >&2; exit 2; fi
src="$1"; ratio="$2"; out="$3"
[ -f "$src/sweep.json" ] && [ -f "$src/cells.json" ] || { echo "zone-ratio: $src is no study copy" >&2; exit 1; }
[ ! -e "$out" ] || { echo "zone-ratio: $out exists; give a new directory" >&2; exit 1; }
cd "$(dirname "$0")/.."
jar=cli/target/evojoint.jar
[ -f "$jar" ] || { echo "zone-ratio: build first (mvn -B -ntp -q -pl cli -am package -DskipTests)" >&2; exit 1; }
mkdir -p "$out"
cp -r "$src/." "$out/"
rm -rf "$out/report"
n=0
for net in "$out"/cells/*/best-net.json; do
  java -jar "$jar" calibrate "$net" --ratio "$ratio" --out "$net.new" >/dev/null
  mv "$net.new" "$net"
  n=$((n + 1))
done
java -jar "$jar" report "$out" --out "$out/report" --formats png >/dev/null
echo "zone-ratio: $n nets calibrated with ratio $ratio; see $out/report/valid-poses.csv"
