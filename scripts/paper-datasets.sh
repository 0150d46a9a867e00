#!/usr/bin/env bash
# Prints the measurements of docs/paper-datasets.md (Markdown tables) from the paper sampler: PCA against the
# radius in both conventions, ambiguous against non-ambiguous, and the spread over seeds (default 200; pass a
# smaller number for a quicker run). Builds the CLI jar if needed; a few seconds on two cores.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/evojoint" --version >/dev/null
exec java -cp "$here/cli/target/evojoint.jar" "$here/scripts/PaperDatasets.java" "${1:-200}"
