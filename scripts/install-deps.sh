#!/usr/bin/env bash
# Installs what monopod needs from Debian 12's archive, only what is missing. Run as root
# (or with sudo available). Idempotent. MONOPOD_DEPS=cli: only what the CLI needs;
# MONOPOD_WITH_FUZZ=1: also clang for the fuzz targets.
set -euo pipefail
# What the CLI needs (MONOPOD_DEPS=cli: the quick start's `monopod run all` and `import monopod`)...
packages=(
  build-essential cmake          # compiler and build system
  ninja-build                    # the build's scheduler (scripts/build.sh)
  libeigen3-dev                  # fixed-size linear algebra
  libboost-dev                   # Boost (Hana, header-only)
  libcli11-dev                   # CLI argument parsing
  nlohmann-json3-dev             # JSON output and --config files (monopod::config)
  libtoml11-dev                  # TOML config files (--config, --print-config)
  python3 python3-matplotlib     # figures from the scenario logs
  python3-dev pybind11-dev       # the Python module (import monopod; MONOPOD_PYTHON)
  python3-numpy                  # its logs and sweep rows as numpy arrays
)
# ... and what the tests and benchmarks add (the default: MONOPOD_DEPS=all).
if [ "${MONOPOD_DEPS:-all}" != cli ]; then
  packages+=(
    doctest-dev                  # unit tests
    libbenchmark-dev             # microbenchmarks
    libmujoco-dev                # independent dynamics cross-check and speed reference
    pkgconf                      # checks the installed monopod.pc (tests)
    libopenmpi-dev openmpi-bin   # monopod sweep --mpi across machines (MONOPOD_MPI; CI runs it under mpirun)
    chromium                     # headless browser for report.html (tests/browser; ~85 s to install)
    doxygen                      # the API reference (cmake --build build --target docs; test docs:no_warnings)
    python3-pytest               # the Python module's tests (tests/python)
  )
fi
# The fuzz targets (scripts/fuzz.sh, the CI's fuzz smoke) need clang and its libFuzzer.
if [ "${MONOPOD_WITH_FUZZ:-0}" = 1 ]; then
  packages+=(clang-14 libclang-rt-14-dev)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
