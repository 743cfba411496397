#!/usr/bin/env bash
# Installs what is missing (scripts/install-deps.sh) and builds everything in Release: the
# library's tests, benchmarks, examples and the CLI (the quick start builds the CLI only).
# Usage: bash scripts/build.sh [BUILD_DIR [CMAKE_ARGS...]]   (default: build). Used by test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
bash scripts/install-deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DMONOPOD_BUILD_TESTS=ON -DMONOPOD_BUILD_BENCHMARKS=ON -DMONOPOD_BUILD_EXAMPLES=ON "$@"
cmake --build "$build" -j"$(nproc)"
