#!/usr/bin/env bash
# Soak test: 10^7 configurations streamed through
# `fwdkin fk --q-file - --format json` in a release build, with flat memory
# (peak RSS checked via /proc) and the throughput printed.
set -euo pipefail
cargo test --release -p fwdkin-cli --test limits -- --ignored --nocapture soak_
