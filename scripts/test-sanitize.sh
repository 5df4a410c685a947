#!/usr/bin/env bash
# CI: the whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (in
# build-asan; no benchmarks, no docgen). Any sanitizer report fails its test: UBSan does not recover, and
# ASan/LSan exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# -O1 with assertions on: a third of -O3's compile time, and what ASan recommends. No docgen: its
# tests (label docs) are left out below. The test executables' own code gets ASan, not UBSan (the
# top CMakeLists.txt): the libraries and the program get both.
BUILD_DIR=build-asan scripts/build.sh -DBATTSWARM_SANITIZE=ON -DBATTSWARM_BENCHMARKS=OFF -DBATTSWARM_DOCGEN=OFF \
  -DCMAKE_CXX_FLAGS_RELEASE=-O1 "$@"
cd build-asan
# -LE: the live Slurm test has its own step (scripts/test-slurm.sh); the doc-number checks (label
# docs) read only committed files with docgen and take minutes here, so the normal stage runs them.
# The three sweeps of every verb's usage and error text (hundreds of process starts) run here too:
# since the program loads OSMesa and FFmpeg only to draw, they take about 30 s here, not minutes.
ctest --output-on-failure -j "$(nproc)" --timeout 1800 -LE 'slurm|docs'
