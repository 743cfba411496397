#!/usr/bin/env bash
# The main job: installs what is missing, builds, then `monopod run all --out out`: every
# scenario into out/NAME/ (log.csv, summary.json, PNG figures and report.html), ending with one
# table of each scenario's key figures beside the paper's. Usage: bash scripts/quickstart.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bash scripts/build.sh "$build"
"$build/bin/monopod" run all --out out
echo "results in out/NAME/ (open out/NAME/report.html in a browser)"
