# Sourced by the doc-number tests: copy() makes $T/r a fresh copy of what tools/docgen reads from
# $ROOT (the docs it fills and the committed results, benchmarks and configs it reads), in one place.
copy() {
  rm -rf "$T/r" && mkdir -p "$T/r/docs"
  cp "$ROOT/README.md" "$T/r/"
  cp "$ROOT/docs/reproduction.md" "$ROOT/docs/analysis.md" "$ROOT/docs/render.md" "$ROOT/docs/method.md" "$T/r/docs/"
  cp -r "$ROOT/docs/results" "$ROOT/docs/bench" "$T/r/docs/"
  cp -r "$ROOT/configs" "$T/r/"
}
