#!/usr/bin/env bash
# The whole test suite, in three builds; each test is compiled and run once:
#   1. BUILD_DIR (Release): the CLI, the benchmarks (built, not run), the examples and the
#      tests that need an optimised build (allocation counts, scenarios, MuJoCo cross-checks,
#      soak) or the CLI (the CLI, README, report, failtest, package and docs tests); then
#      they run;
#   2. BUILD_DIR-sanitize: the unit and fault tests (every block, plant, stepper and
#      parser, the hot loops included) built with AddressSanitizer and
#      UndefinedBehaviorSanitizer (MONOPOD_SANITIZE) at -Og with assertions on (Eigen's
#      included), then run. -Og rather than -O1: test_dual.cpp compiles in 30.9 CPU s
#      instead of 42.7 s, and on a fresh clone the build took 250 s instead of 348 s and
#      its tests 17 s instead of 14 s; -O0 builds faster still but its tests take 187 s;
#   3. BUILD_DIR-fuzz (clang 14): the libFuzzer targets, each run 10 s on its corpus.
# Each phase prints its wall time ("test: ... took N s").
# Installs what is missing with apt-get (scripts/install-deps.sh) first.
# Usage: bash scripts/test.sh [BUILD_DIR]   (default: build). MONOPOD_QUICK=1: build 1 only,
# with every test kind in it.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
jobs=$(nproc)
start=$SECONDS
phase() { echo "test: $1 took $((SECONDS - start)) s"; start=$SECONDS; }
# Ninja for a new build directory (as scripts/build.sh); one configured before keeps its own.
generator() { if [ ! -f "$1/CMakeCache.txt" ] && command -v ninja >/dev/null; then echo "-GNinja"; fi; }
MONOPOD_WITH_FUZZ=$([ "${MONOPOD_QUICK:-0}" = 1 ] && echo 0 || echo 1) bash scripts/install-deps.sh
phase "installs"
if [ "${MONOPOD_QUICK:-0}" = 1 ]; then
  bash scripts/build.sh "$build" -DMONOPOD_TEST_LABELS="unit;alloc;crosscheck;scenario;fault;soak"
else
  bash scripts/build.sh "$build" -DMONOPOD_TEST_LABELS="alloc;crosscheck;scenario;soak"
fi
phase "Release build"
ctest --test-dir "$build" --output-on-failure -j"$jobs"
phase "Release tests"
[ "${MONOPOD_QUICK:-0}" = 1 ] && exit 0

echo "test: sanitizers (ASan + UBSan)"
cmake -S . -B "$build-sanitize" $(generator "$build-sanitize") -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-Og -DMONOPOD_SANITIZE=ON -DMONOPOD_BUILD_APPS=OFF \
      -DMONOPOD_BUILD_BENCHMARKS=OFF -DMONOPOD_BUILD_EXAMPLES=OFF -DMONOPOD_TEST_LABELS="unit;fault"
cmake --build "$build-sanitize" -j"$jobs"
phase "sanitizer build"
ctest --test-dir "$build-sanitize" --output-on-failure -j"$jobs" -L "unit|fault"
phase "sanitizer tests"

echo "test: fuzz smoke (10 s per target)"
cmake -S . -B "$build-fuzz" $(generator "$build-fuzz") -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
      -DCMAKE_CXX_COMPILER=clang++-14 -DMONOPOD_FUZZ=ON \
      -DMONOPOD_BUILD_TESTS=OFF -DMONOPOD_BUILD_BENCHMARKS=OFF -DMONOPOD_BUILD_EXAMPLES=OFF -DMONOPOD_BUILD_APPS=OFF
cmake --build "$build-fuzz" -j"$jobs"
ctest --test-dir "$build-fuzz" --output-on-failure -j"$jobs" -L fuzz
phase "fuzz build and smoke"
