#!/usr/bin/env bash
# Re-runs the performance figures of the README (section "performance"):
# `fwdkin bench` for the portable and the native (-C target-cpu=native) build on
# Panda, UR5 and the 32-DOF humanoid, then Pinocchio on the same URDFs if its
# comparison script is there ($PINOCCHIO, or ../shared/bench/pinocchio/compare.sh; optional).
#   crates/fwdkin/benches/report.sh [--statistic min]
set -euo pipefail
cd "$(dirname "$0")/../../.."
data=crates/fwdkin/tests/data
robots=("$data/urdf/panda_nomimic.urdf" "$data/robots/ur5.urdf" "$data/urdf/humanoid32.urdf")
lscpu | grep 'Model name' || true
cargo build --release -q -p fwdkin-cli
CARGO_TARGET_DIR=target/native RUSTFLAGS="-C target-cpu=native" cargo build --release -q -p fwdkin-cli
for r in "${robots[@]}"; do
  for bin in target/release/fwdkin target/native/release/fwdkin; do
    echo "== $bin $(basename "$r")"
    "$bin" bench "$r" --configs 4096 --reps 21 --format json "$@" | python3 -c 'import json, sys
d = json.load(sys.stdin)
print({k: d[k] for k in ["single_all_frames_ns", "batch_ee_ns_per_config", "batch_ee_ns_per_config_all_threads", "threads"]}, len(d["ee_frames"]), "ee frames")' 
  done
  for pin in "${PINOCCHIO:-}" ../shared/bench/pinocchio/compare.sh ../../shared/bench/pinocchio/compare.sh; do
    if [ -n "$pin" ] && [ -x "$pin" ]; then "$pin" "$r" | grep -v ratio; break; fi
  done
done
