#!/usr/bin/env bash
# The doc-number check must fail on a number changed inside a generated region and on a number typed
# outside one (the committed docs passing is DocNumbers.CommittedDocsMatchResults).
#   doc_numbers_test.sh DOCGEN ROOT
set -euo pipefail
DOCGEN=$1 ROOT=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/docgen_copy.sh"  # copy(): a fresh copy of what docgen reads
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_fail() {  # MODE WHAT PATTERN...
  local mode=$1 what=$2 rc
  shift 2
  set +e
  "$DOCGEN" "$T/r" "$mode" 2>"$T/err"
  rc=$?
  set -e
  [ "$rc" = 1 ] || { cat "$T/err" >&2; fail "$what: exit $rc, expected 1"; }
  for p in "$@"; do
    grep -q "$p" "$T/err" || { cat "$T/err" >&2; fail "$what: no '$p' in the message"; }
  done
  echo "ok: $what"
}

# a wrong number inside a region of reproduction.md (the audit's "1.34-1.40x" kind of error) and an
# edited verdict in the README's claims table, both in one run (a full check reads every batch)
copy
perl -0pi -e 's/(<!-- gen [^>]*-->\n[^<]*?)(\d)\.(\d\d)x/$1 . (($2 + 1) % 10) . ".$3x"/e' "$T/r/docs/reproduction.md"
cmp -s "$ROOT/docs/reproduction.md" "$T/r/docs/reproduction.md" && fail "the reproduction.md edit changed nothing"
perl -0pi -e 's/(<!-- gen \{readme_claims_table[^>]*-->\n[^\n]*\n[^\n]*\n\|[^|]*\| \*\*)does not hold/$1holds/' "$T/r/README.md"
cmp -s "$ROOT/README.md" "$T/r/README.md" && fail "the README edit changed nothing"
expect_fail --check "a changed number and an edited verdict" \
  "docs/reproduction.md:.*differs from what the committed results give" "README.md:.*differs from what the committed results give"

# the starting-charge study's per-level pair edited in the README (the own-vs-same reading); the
# pair is read from the committed README, so running the study again does not break the test
pair=$(grep -o '\*\*The starting charge\.\*\*.*' "$ROOT/README.md" | grep -oE '[0-9]\.[0-9]{2}x against [0-9]\.[0-9]{2}x' | head -1)
[ -n "$pair" ] || fail "no own-against-same pair in the README's starting-charge sentence"
copy
perl -0pi -e 's/(\*\*The starting charge\.\*\*[^\n]*?\d\.\d\dx against )(\d)\.(\d\d)x/$1 . (($2 + 1) % 10) . ".$3x"/e' "$T/r/README.md"
cmp -s "$ROOT/README.md" "$T/r/README.md" && fail "the starting-charge edit changed nothing"
expect_fail --check "an edited starting-charge gain" "README.md:.*differs from what the committed results give" "generated:.*$pair"

# a fidelity margin the batch does not declare is refused, not computed (the typed margin is checked)
copy
perl -0pi -e 's/\{fid_eq fidelity_fresh eta 10\}/{fid_eq fidelity_fresh eta 7}/' "$T/r/README.md"
cmp -s "$ROOT/README.md" "$T/r/README.md" && fail "the margin edit changed nothing"
set +e
"$DOCGEN" "$T/r" 2>"$T/err"
rc=$?
set -e
[ "$rc" = 2 ] || { cat "$T/err" >&2; fail "an undeclared margin: exit $rc, expected 2"; }
grep -q "README.md:.*fidelity_fresh.yaml declares no relative equivalence on eta_prime" "$T/err" || { cat "$T/err" >&2; fail "an undeclared margin: wrong message"; }
echo "ok: an undeclared fidelity margin"

# a number typed outside any region: --check and --lint both refuse it
copy
"$DOCGEN" "$T/r" --lint || fail "the unchanged docs fail the digit check"
printf '\nAt 256 robots Null gains 9.99x.\n' >> "$T/r/docs/reproduction.md"
expect_fail --lint "a hand-typed number in reproduction.md" "reproduction.md:.*a number typed by hand"

# the same in the README's results section, but not in its sections without generated numbers
copy
perl -0pi -e 's/(## Results[^\n]*\n)/$1\nNull wins at 7 of 8 sizes.\n/' "$T/r/README.md"
expect_fail --lint "a hand-typed number in the README's results" "README.md:.*a number typed by hand"
copy
perl -0pi -e 's/(## Determinism[^\n]*\n)/$1\nRuns 7 times faster.\n/' "$T/r/README.md"
"$DOCGEN" "$T/r" --lint || fail "a number outside the README's results and speed sections was refused"
echo "ok: numbers outside the README's results and speed sections are not checked"
echo "all doc-number checks behave"
