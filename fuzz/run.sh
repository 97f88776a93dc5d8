#!/usr/bin/env bash
# Coverage-guided fuzzing of one parser with cargo-fuzz (libFuzzer), on stable Rust:
#   fuzz/run.sh TARGET [SECONDS] [more libFuzzer options]
# TARGET is urdf, mjcf, xacro, model-file, ets or expr; SECONDS defaults to 60.
# No sanitizer (`-s none`: fwdkin has no unsafe code, and AddressSanitizer needs nightly);
# release build with debug assertions, so an integer overflow panics too. The corpus grows
# under fuzz/corpus/TARGET; a crash is written to fuzz/artifacts/TARGET/ and replayed with
# `cargo fuzz run -s none TARGET fuzz/artifacts/TARGET/crash-…`. See docs/fuzzing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
target="${1:?usage: fuzz/run.sh TARGET [SECONDS] [libFuzzer options]}"
seconds="${2:-60}"
shift $(( $# < 2 ? $# : 2 ))
[ -d "fuzz/corpus/$target" ] || fuzz/seed-corpora.sh
cargo fuzz run -s none "$target" "fuzz/corpus/$target" -- \
  -dict="fuzz/corpus/$target.dict" -max_total_time="$seconds" -timeout=10 -max_len=65536 \
  -print_final_stats=1 "$@"
