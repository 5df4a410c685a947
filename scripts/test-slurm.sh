#!/usr/bin/env bash
# The live Slurm test as its own step: installs the slurm group (slurm-wlm, munge), builds, and
# runs the ctest tests labelled slurm (tests/slurm/live_test.sh: a real single-node cluster).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh slurm
scripts/build.sh
cd "${BUILD_DIR:-build}"
ctest -L slurm --output-on-failure --timeout 900
