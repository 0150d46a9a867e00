#!/usr/bin/env bash
# Prints the measurements of fact (e) in docs/paper-datasets.md (a Markdown table): the paper sampler's ambiguous
# datasets at 120 and 150 degrees with their targets on the input's and on the canonical hemisphere, for both
# target kinds. Pass a pattern count (default 1000). Builds the CLI jar if needed; a few seconds on two cores.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/evojoint" --version >/dev/null
exec java -cp "$here/cli/target/evojoint.jar" "$here/scripts/TargetHemispheres.java" "${1:-1000}"
