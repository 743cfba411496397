#!/usr/bin/env bash
# Builds the libFuzzer targets with clang 14 (-fsanitize=fuzzer,address,undefined) and runs
# each on its corpus for SECONDS (default 60). New interesting inputs are added to the
# corpus in tests/fuzz/corpus/NAME/ (kept in the repository); a crash leaves its input as
# build-fuzz/fuzz/crash-* and fails the script.
# Usage: bash scripts/fuzz.sh [SECONDS] [BUILD_DIR]   (default: 60, build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build-fuzz}
MONOPOD_WITH_FUZZ=1 bash scripts/install-deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DMONOPOD_FUZZ=ON \
      -DMONOPOD_BUILD_TESTS=OFF -DMONOPOD_BUILD_BENCHMARKS=OFF -DMONOPOD_BUILD_EXAMPLES=OFF -DMONOPOD_BUILD_APPS=OFF
cmake --build "$build" -j"$(nproc)"
for name in config_file set number_list sweep_spec; do
  dict=()
  [ -f "tests/fuzz/$name.dict" ] && dict=(-dict="$PWD/tests/fuzz/$name.dict")
  echo "fuzz: $name for $seconds s"
  (cd "$build/fuzz" && ./fuzz_"$name" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
      -print_final_stats=1 "${dict[@]}" "$OLDPWD/tests/fuzz/corpus/$name")
done
