#!/usr/bin/env bash
# Installs the Debian 12 packages magfx needs that are not installed yet.
# Each package is named in README.md ("Dependencies") with the reason it is there.
set -euo pipefail

packages=(
  cmake ninja-build g++ clang           # build; clang++ for the cross-compiler determinism test
  libclang-rt-14-dev                    # libFuzzer and the sanitizer runtimes of clang (preset fuzz)
  clang-format clang-tidy               # scripts/lint.sh (style checks, run by .ci/run)
  python3                               # lint.sh reads the compile database; snapshot-outputs.sh
  libeigen3-dev                         # ref/: double-precision reference model
  libboost1.81-dev libboost-json1.81-dev libboost-program-options1.81-dev
  libgtest-dev libgmock-dev             # tests
  libbenchmark-dev                      # bench/magfx_bench
  libssl-dev                            # vectors/: SHA-256 of every vector file (OpenSSL EVP)
  gnuplot-nox                           # magfx budget plots
  iverilog verilator yosys              # hdl/: simulators, lint, synthesis; dpi/: the scoreboard
  pybind11-dev python3-dev python3-numpy  # python/: the Python module magfx
  python3-pytest python3-matplotlib     # its pytest suite; the README's plotting example
  pkgconf                               # tests/install: the installed magfx.pc is used
  nextpnr-ice40 fpga-icestorm           # scripts/pnr-table.sh: iCE40 UP5K place and route
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "magfx: installing missing packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "magfx: not root; run as root or install them yourself" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
