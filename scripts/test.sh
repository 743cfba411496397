#!/usr/bin/env bash
# Installs what is missing, builds everything (Release) and runs the whole test suite with
# ctest. Usage: bash scripts/test.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bash scripts/build.sh "$build"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
