#!/usr/bin/env bash
# Builds and runs every Google Benchmark suite; JSON results go to bench-results/<suite>.json.
# Speed targets live here, never in unit tests. Extra args go to every benchmark binary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p bench-results
for b in build/tests/bench/*_bench; do
  name=$(basename "$b")
  echo "== $name"
  "$b" --benchmark_out="bench-results/$name.json" --benchmark_out_format=json "$@"
done
echo "bench: results in bench-results/"
