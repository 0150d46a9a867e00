#!/usr/bin/env bash
# Measures the 3D limb view's frame time with 5000 test patterns while the camera orbits
# (org.evojoint.gui.limb.FrameTimeMain; docs/performance.md, "GUI: 3D view frame time").
# Usage: scripts/frame-time.sh [PATTERNS [SECONDS]]; extra JVM options in FRAME_TIME_JAVA_OPTS, for example
# FRAME_TIME_JAVA_OPTS=-Djavafx.animation.fullspeed=true to lift JavaFX's 60-frames-per-second pacing.
# Without a DISPLAY it runs under xvfb-run; 3D under Xvfb needs -Dprism.forceGPU=true (Mesa's llvmpipe), set here.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jar="$here/gui/target/evojoint-gui.jar"
cd "$here"
if [ ! -f "$jar" ] || [ -n "$(find pom.xml core/src/main gui/src/main gui/pom.xml -newer "$jar" -print -quit)" ]; then
  echo "frame-time: building the gui jar..." >&2
  mvn -q -B -ntp -DskipTests -pl gui -am package >&2
fi
cmd=(java -Dprism.forceGPU=true ${FRAME_TIME_JAVA_OPTS:-} -cp "$jar" org.evojoint.gui.limb.FrameTimeMain
     samples/regular-cone-20.json samples/nets/regular-cone-20.net.json "${1:-5000}" "${2:-10}")
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1280x800x24" "${cmd[@]}"
fi
exec "${cmd[@]}"
