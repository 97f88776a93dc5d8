#!/usr/bin/env bash
# Writes the starting corpus and dictionary of each cargo-fuzz target from the repository's
# test data, with the same seeds the mutation fuzzer reads (crates/fwdkin-fuzz/src/seeds.rs):
# fuzz/corpus/TARGET/seed-NNNN.EXT and fuzz/corpus/TARGET.dict. Nothing here is committed:
# run it again after the test data change. See docs/fuzzing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --quiet -p fwdkin-fuzz -- all --write-seeds fuzz/corpus
