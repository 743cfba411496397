#!/usr/bin/env bash
# Installs what is missing (scripts/install-deps.sh) and builds everything in Release: the
# library's tests, benchmarks, examples and the CLI (the quick start builds the CLI only).
# Usage: bash scripts/build.sh [BUILD_DIR [CMAKE_ARGS...]]   (default: build). Used by test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
bash scripts/install-deps.sh
# Ninja for a new build directory: its compiles do not wait for the libraries their target
# links (make's do), which took the Release CI build from 565 s to 364 s on 2 cores with the
# same 640 CPU s. A directory configured before keeps its generator.
generator=()
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DMONOPOD_BUILD_TESTS=ON -DMONOPOD_BUILD_BENCHMARKS=ON -DMONOPOD_BUILD_EXAMPLES=ON "$@"
cmake --build "$build" -j"$(nproc)"
