#!/usr/bin/env bash
# Regenerates the committed golden vector sets under vectors/golden/<spec>/<scenario>/.
# tests/vectors/golden_vectors.cpp regenerates the same sets with the same command lines and
# diffs them byte for byte (manifest "generator" block aside), so run this after any change that
# is meant to change the vectors, and commit the result.
# Usage: scripts/regen-golden.sh [path/to/magfx]   (default build/release/apps/magfx)
set -euo pipefail
cd "$(dirname "$0")/.."
magfx=${1:-build/release/apps/magfx}
# The list is shared with the test: one set per line, "spec scenario extra-arguments".
while read -r spec scenario extra; do
  [[ -z "$spec" || "$spec" == \#* ]] && continue
  out=vectors/golden/$spec/$scenario
  rm -rf "$out"
  # shellcheck disable=SC2086
  "$magfx" vectors --spec "$spec" --scenario "$scenario" $extra --out "$out" --force >/dev/null
  echo "regenerated $out"
done < vectors/golden/sets.txt
