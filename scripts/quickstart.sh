#!/usr/bin/env bash
# The main job: installs what the CLI needs, builds the CLI and the Python module only (not
# the tests, benchmarks or examples), then `monopod run all --out out`: every scenario into
# out/NAME/ (log.csv, summary.json, PNG figures and report.html), ending with one table of
# each scenario's key figures beside the paper's; then `import monopod` from the build tree.
# Usage: bash scripts/quickstart.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
MONOPOD_DEPS=cli bash scripts/install-deps.sh
# Ninja for a new build directory (as scripts/build.sh); one configured before keeps its own.
generator=()
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DMONOPOD_BUILD_TESTS=OFF -DMONOPOD_BUILD_BENCHMARKS=OFF
targets=(monopod_cli)
grep -q "^MONOPOD_PYTHON:BOOL=ON" "$build/CMakeCache.txt" && targets+=(monopod_python)
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
"$build/bin/monopod" run all --out out
echo "results in out/NAME/ (open out/NAME/report.html in a browser)"
if [[ " ${targets[*]} " == *" monopod_python "* ]]; then
  PYTHONPATH="$build/python" /usr/bin/python3 -c "import monopod; print('import monopod: ok,', len(monopod.scenarios()), 'scenarios')"
  echo "Python: PYTHONPATH=$build/python python3 -c \"import monopod\" (README: Python)"
fi
