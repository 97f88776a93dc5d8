#!/usr/bin/env bash
# API docs as a product: `cargo doc` of the library (every feature) and of the
# CLI with no warning — broken intra-doc links, missing docs, bad HTML in doc
# comments all fail. The README's and the guide's examples are run by
# `cargo test` (the doc tests of crates/fwdkin, and
# crates/fwdkin-cli/tests/docs_examples.rs).
#
# Two runs, not one `cargo doc --workspace`: the `fwdkin` binary and the
# `fwdkin` library would share target/doc/fwdkin/ (cargo issue 6313, an
# "output filename collision" warning) and the binary's page would replace
# the library's. Once the binary target in crates/fwdkin-cli/Cargo.toml says
# `doc = false`, one `cargo doc --workspace --all-features --no-deps` does.
set -euo pipefail
cd "$(dirname "$0")/../.."

check() {
  local log
  log=$(mktemp)
  RUSTDOCFLAGS="-D warnings" cargo doc --no-deps "$@" 2>&1 | tee "$log"
  if grep -q '^warning' "$log"; then
    echo "05-docs: cargo doc $* printed warnings" >&2
    exit 1
  fi
}
check -p fwdkin --all-features
check -p fwdkin-cli --target-dir target/doc-cli
grep -q 'First steps: a model, its data, a pose' target/doc/fwdkin/index.html || {
  echo "05-docs: target/doc/fwdkin/index.html is not the library's page" >&2
  exit 1
}
echo "05-docs: cargo doc clean"
