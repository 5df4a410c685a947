#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan+UBSan) into ${BUILD_DIR:-build-fuzz} and runs each
# for SECONDS (default 20) from the committed seed corpus in tests/fuzz/corpus/<target>.
#   scripts/fuzz.sh           # CI: 20 s per target
#   scripts/fuzz.sh 3600      # a developer's long run
# New inputs go to BUILD_DIR/corpus/<target> (not committed); a finding (crash, hang over 30 s,
# sanitizer report, leak, an error message that is not one located line) ends the script
# with exit 1 and leaves BUILD_DIR/findings/<target>/crash-* etc. Fix it, then add the file to
# tests/fuzz/corpus/<target>/ so that every later run replays it.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-20}
BUILD_DIR=${BUILD_DIR:-build-fuzz}
TARGETS=(config override batch csv trajectory)
scripts/install-deps.sh fuzz
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
mkdir -p "$BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DBATTSWARM_FUZZ=ON -DBATTSWARM_BENCHMARKS=OFF "${launcher[@]}" \
  > "$BUILD_DIR/configure.log" 2>&1 || { cat "$BUILD_DIR/configure.log"; exit 1; }
cmake --build "$BUILD_DIR" -j "$(nproc)" --target "${TARGETS[@]/#/fuzz_}"
status=0
# one target: its log in BUILD_DIR/fuzz_<t>.log, its exit status in BUILD_DIR/fuzz_<t>.status
fuzz_one() {
  local t=$1
  mkdir -p "$BUILD_DIR/corpus/$t" "$BUILD_DIR/findings/$t"
  local dict=(-dict=tests/fuzz/yaml.dict)
  [ "$t" = csv ] && dict=(-dict=tests/fuzz/csv.dict)
  [ "$t" = trajectory ] && dict=()  # binary records: no text dictionary
  # each target's scratch folder under BUILD_DIR, emptied after it: libFuzzer ends with _Exit at
  # its time limit, so a target's own atexit cleanup does not run
  local tmp
  tmp=$(cd "$BUILD_DIR" && pwd)/tmp-$t
  rm -rf "$tmp" && mkdir -p "$tmp"
  # the first corpus folder takes new inputs, the committed one only seeds; libFuzzer's status
  # lines go to the log, not to CI's output
  local st=0
  TMPDIR=$tmp "$BUILD_DIR/tests/fuzz/fuzz_$t" "$BUILD_DIR/corpus/$t" "tests/fuzz/corpus/$t" "${dict[@]}" \
    -max_total_time="$SECONDS_PER_TARGET" -timeout=30 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$BUILD_DIR/findings/$t/" -print_final_stats=1 > "$BUILD_DIR/fuzz_$t.log" 2>&1 || st=$?
  [ "$st" -eq 0 ] && rm -rf "$tmp"
  echo "$st" > "$BUILD_DIR/fuzz_$t.status"
}
# the targets run side by side, one per core (each is one process): the same seconds per target
# in less wall time; their results are printed in the order of TARGETS
jobs_max=$(nproc)
for t in "${TARGETS[@]}"; do
  echo "fuzz: $t for ${SECONDS_PER_TARGET}s"
  rm -f "$BUILD_DIR/fuzz_$t.status"
  fuzz_one "$t" &
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || true; done
done
wait
for t in "${TARGETS[@]}"; do
  if [ "$(cat "$BUILD_DIR/fuzz_$t.status" 2> /dev/null)" != 0 ]; then
    tail -n 60 "$BUILD_DIR/fuzz_$t.log"
    echo "fuzz: $t found a problem; the input is in $BUILD_DIR/findings/$t/" >&2
    status=1
    continue
  fi
  echo -n "fuzz: $t: "
  grep -E "^stat::(number_of_executed_units|peak_rss_mb|new_units_added)" "$BUILD_DIR/fuzz_$t.log" | tr '\n' ' '
  echo
done
exit $status
