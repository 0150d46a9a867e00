#!/usr/bin/env bash
# Saves a screenshot of every view of the desktop application, with real data, to docs/images/<view>.png
# (org.evojoint.gui.app.Screenshots: the regular sample, a short evolution, its best net and member).
# Runs on a virtual display (xvfb-run) unless SCREENSHOTS_DISPLAY names one to use (e.g. :77), and with
# -Dprism.forceGPU=true, without which JavaFX has no 3D on Mesa's software renderer (docs/gui.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$here/docs/images}"
jar="$here/gui/target/evojoint-gui.jar"
# the launcher builds the jar when it is missing or stale; --help opens no window
"$here/evojoint" gui --help >/dev/null
run=(java -Dprism.forceGPU=true ${EVOJOINT_JAVA_OPTS:-} -cp "$jar" org.evojoint.gui.app.Screenshots "$out")
cd "$here"
if [ -n "${SCREENSHOTS_DISPLAY:-}" ]; then
  DISPLAY="$SCREENSHOTS_DISPLAY" "${run[@]}"
else
  command -v xvfb-run >/dev/null || { echo "screenshots: xvfb-run is needed (apt-get install xvfb xauth)" >&2; exit 1; }
  xvfb-run -a -s "-screen 0 1280x800x24" "${run[@]}"
fi
