#!/usr/bin/env bash
# The main job: install packages, build, run the default experiment (plots and a video) into out/main.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
OUT=${OUT:-out/main}
./build/app/battswarm run configs/demo.yaml -o "$OUT/demo"
echo "main: outputs in $OUT"
