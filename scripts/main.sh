#!/usr/bin/env bash
# The main job: install what is missing, build (release), and run magfx on a shipped recording.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j2
build/release/apps/magfx calibrate --in data/sunsided-fullsphere/hmc5883l_compass.csv \
  --method ellipsoid-lm --out build/release/calib.json
