#!/usr/bin/env bash
# Fuzz smoke (issue #11): the seeded mutation fuzzer (crates/fwdkin-fuzz) in a release build,
# a few seconds per parser with a fixed seed, so the same inputs run every time. Failures
# listed in crates/fwdkin-fuzz/known-failures.txt (reported, not fixed yet) are counted
# but do not fail the step; any other panic, abort, finding or input slower than 20 s does, and the
# input is left under $CRASHES with the seed and index to reproduce it (docs/fuzzing.md).
# The property tests (crates/fwdkin/tests/properties.rs) run in `cargo test`.
# The coverage-guided targets (fuzz/, cargo-fuzz) are not run here: installing cargo-fuzz from
# crates.io and building the instrumented targets take minutes, not seconds (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -p fwdkin-fuzz
fuzz="${CARGO_TARGET_DIR:-target}/release/fwdkin-fuzz"
CRASHES="${CRASHES:-${TMPDIR:-/tmp}/fwdkin-fuzz-crashes}"
known=crates/fwdkin-fuzz/known-failures.txt
status=0
for spec in urdf:3000 mjcf:3000 xacro:1500 model-file:3000 ets:30000 expr:8000; do
  target="${spec%%:*}" inputs="${spec##*:}"
  timeout 120 "$fuzz" "$target" --inputs "$inputs" --seed 2026 --jobs 2 \
    --known "$known" --slow 20 --crashes "$CRASHES" 2> >(grep -v '^  ' >&2) || status=1
done
[ "$status" = 0 ] || echo "fuzz smoke: failing inputs are in $CRASHES" >&2
exit "$status"
