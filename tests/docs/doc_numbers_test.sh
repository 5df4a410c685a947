#!/usr/bin/env bash
# The doc-number check must fail on a number changed inside a generated region and on a number typed
# outside one, and pass on the committed docs copied as they are.
#   doc_numbers_test.sh DOCGEN ROOT
set -euo pipefail
DOCGEN=$1 ROOT=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
copy() {  # a fresh copy of what docgen reads
  rm -rf "$T/r" && mkdir -p "$T/r/docs"
  cp "$ROOT/README.md" "$T/r/"
  cp "$ROOT/docs/reproduction.md" "$ROOT/docs/analysis.md" "$T/r/docs/"
  cp -r "$ROOT/docs/results" "$ROOT/docs/bench" "$T/r/docs/"
  cp -r "$ROOT/configs" "$T/r/"
}
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_fail() {  # WHAT PATTERN
  set +e
  "$DOCGEN" "$T/r" --check 2>"$T/err"
  rc=$?
  set -e
  [ "$rc" = 1 ] || { cat "$T/err" >&2; fail "$1: exit $rc, expected 1"; }
  grep -q "$2" "$T/err" || { cat "$T/err" >&2; fail "$1: no '$2' in the message"; }
  echo "ok: $1"
}

copy
"$DOCGEN" "$T/r" --check || fail "the unchanged copy does not pass"
echo "ok: unchanged docs pass"

# a wrong number inside a generated region (the audit's "1.34-1.40x" kind of error)
copy
perl -0pi -e 's/(<!-- gen [^>]*-->\n[^<]*?)(\d)\.(\d\d)x/$1 . (($2 + 1) % 10) . ".$3x"/e' "$T/r/docs/reproduction.md"
cmp -s "$ROOT/docs/reproduction.md" "$T/r/docs/reproduction.md" && fail "the edit changed nothing"
expect_fail "a changed number in a region" "differs from what the committed results give"

# a number typed outside any region
copy
printf '\nAt 256 robots Null gains 9.99x.\n' >> "$T/r/docs/reproduction.md"
expect_fail "a hand-typed number in reproduction.md" "reproduction.md:.*a number typed by hand"

# the same in the README's results section
copy
perl -0pi -e 's/(## Results[^\n]*\n)/$1\nNull wins at 7 of 8 sizes.\n/' "$T/r/README.md"
expect_fail "a hand-typed number in the README's results" "README.md:.*a number typed by hand"

# a region whose rendering was edited by hand in the README
copy
perl -0pi -e 's/(<!-- gen \{readme_claims_table[^>]*-->\n[^\n]*\n[^\n]*\n\|[^|]*\| \*\*)does not hold/$1holds/' "$T/r/README.md"
cmp -s "$ROOT/README.md" "$T/r/README.md" && fail "the README edit changed nothing"
expect_fail "an edited verdict in the README's claims table" "README.md:.*differs"
echo "all doc-number checks behave"
