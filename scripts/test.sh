#!/usr/bin/env bash
# The tests: install what is missing, then build and run the suite twice,
# once optimised (release) and once under AddressSanitizer + UBSan (debug).
# Tests labelled "long" are left to `ctest --preset long`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
for preset in release debug; do
  echo "== magfx tests: preset $preset"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j2
  ctest --preset "$preset"
done
