#!/usr/bin/env bash
# urdfdom's check_urdf accepts every URDF fwdkin exports (every built-in,
# reference robot and the joint-type zoo).
set -euo pipefail
if ! command -v check_urdf >/dev/null 2>&1; then
  apt-get update -qq
  apt-get install -y --no-install-recommends liburdfdom-tools
fi
cargo test -p fwdkin --test urdf_export_tools -- --ignored
