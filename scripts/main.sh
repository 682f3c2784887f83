#!/usr/bin/env bash
# The main job: install what is missing, build (release), then
#  1. calibrate a shipped real recording (HMC5883L full sphere) and print the fit and its quality;
#  2. generate the default golden vector set (default-16, random) with its manifest, check it
#     against the models and its hashes, and print its error budget.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j2
magfx=build/release/apps/magfx
out=build/release/main-job
mkdir -p "$out"
echo "== magfx calibrate: data/sunsided-fullsphere/hmc5883l_compass.csv"
"$magfx" calibrate --in data/sunsided-fullsphere/hmc5883l_compass.csv --method ellipsoid-lm \
  --out "$out/calib.json"
echo
echo "== magfx vectors: default golden set (default-16, random, 256 records) -> $out/vectors"
rm -rf "$out/vectors"
"$magfx" vectors --spec default-16 --scenario random --count 256 --seed 1 --out "$out/vectors"
"$magfx" replay --vectors "$out/vectors"
echo
echo "== magfx budget: default-16"
"$magfx" budget --spec default-16 --count 200000
