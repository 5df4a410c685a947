#!/usr/bin/env bash
# Installs packages, builds, and runs every test through ctest but the live Slurm one.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
cd build
# -LE slurm: the live Slurm test is its own step (scripts/test-slurm.sh)
ctest --output-on-failure -j "$(nproc)" --timeout 900 -LE slurm
