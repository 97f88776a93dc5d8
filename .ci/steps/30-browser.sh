#!/usr/bin/env bash
# `fwdkin view` in a real browser: headless Chromium (Debian's `chromium`)
# driven by playwright-core (npm), against `fwdkin view --port 0 --no-open`.
# Installs: chromium (apt, --no-install-recommends), crates/fwdkin-cli/tests/browser (npm ci).
set -euo pipefail
cd "$(dirname "$0")/../.."
if ! command -v chromium >/dev/null; then
  apt-get install -y --no-install-recommends chromium >/dev/null \
    || { apt-get update >/dev/null && apt-get install -y --no-install-recommends chromium >/dev/null; }
fi
cargo build -p fwdkin-cli --bin fwdkin
cd crates/fwdkin-cli/tests/browser
npm ci --no-audit --no-fund
FWDKIN="$PWD/../../../../target/debug/fwdkin" CHROMIUM="$(command -v chromium)" \
  timeout 120 node --test --test-concurrency=1 viewer.test.mjs
