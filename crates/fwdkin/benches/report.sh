#!/usr/bin/env bash
# Re-runs the performance figures of the README (section "Performance"):
# `fwdkin bench` of the default build (`cargo build --release`) and of the native
# build (-C target-cpu=native) on Panda, UR5 and the 32-DOF humanoid, each robot
# followed at once by Pinocchio on the same URDF ($PINOCCHIO, or
# ../shared/bench/pinocchio/compare.sh; optional), with the frame fwdkin's bench
# takes the Jacobian of as Pinocchio's check link, so both time the same Jacobian.
# Prints one table per robot: fwdkin default, fwdkin native, Pinocchio, and
# Pinocchio's time over fwdkin's (the ratio: > 1 means fwdkin is faster).
#   crates/fwdkin/benches/report.sh [--statistic min]   (other arguments go to `fwdkin bench`)
# BUILD=0 skips the two cargo builds (binaries already built).
set -euo pipefail
cd "$(dirname "$0")/../../.."
data=crates/fwdkin/tests/data
robots=("$data/urdf/panda_nomimic.urdf" "$data/robots/ur5.urdf" "$data/urdf/humanoid32.urdf")
target=${CARGO_TARGET_DIR:-target}
lscpu | grep 'Model name' || true
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), $(date -u '+%Y-%m-%d %H:%M UTC')"
if [ "${BUILD:-1}" != 0 ]; then
  cargo build --release -q -p fwdkin-cli
  CARGO_TARGET_DIR=$target/native RUSTFLAGS="-C target-cpu=native" cargo build --release -q -p fwdkin-cli
fi
pin=
for p in "${PINOCCHIO:-}" ../shared/bench/pinocchio/compare.sh ../../shared/bench/pinocchio/compare.sh; do
  if [ -n "$p" ] && [ -x "$p" ]; then pin=$p; break; fi
done
stat=median
for a in "$@"; do if [ "$a" = min ]; then stat=min; fi; done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in "${robots[@]}"; do
  name=$(basename "$r" .urdf)
  "$target/release/fwdkin" bench "$r" --configs 4096 --reps 21 --format json "$@" >"$tmp/default.json"
  "$target/native/release/fwdkin" bench "$r" --configs 4096 --reps 21 --format json "$@" >"$tmp/native.json"
  frame=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["jacobian_frame"])' "$tmp/default.json")
  : >"$tmp/pin.json"
  if [ -n "$pin" ]; then "$pin" "$r" "$frame" >"$tmp/pin.json"; fi
  python3 - "$name" "$stat" "$tmp/default.json" "$tmp/native.json" "$tmp/pin.json" <<'EOF'
import json, sys
name, stat, default, native, pin = sys.argv[1:]
d, n = json.load(open(default)), json.load(open(native))
p = {}
for line in open(pin):
    v = json.loads(line)
    if "ns_median" in v:
        p[v["variant"]] = v["ns_" + stat]
print(f"== {name}: {d['dof']} DOF, {d['frames']} frames, Jacobian of {d['jacobian_frame']}, "
      f"{stat} of {d['reps']} runs; isa {d['isa']} (default build), {n['isa']} (native)")
rows = [  # (what, fwdkin key, Pinocchio variant it is compared with)
    ("single, all frames", "single_all_frames_ns", "fk+frames"),
    ("batch ee poses, 1 thread", "batch_ee_ns_per_config", "fk"),
    (f"batch ee poses, {d['threads']} threads", "batch_ee_ns_per_config_all_threads", None),
    ("Jacobian", "jacobian_ns", "frame-jacobian"),
    ("FK + Jacobian", "fk_jacobian_ns", "joint-jacobians+get"),
    ("batch Jacobian, 1 thread", "batch_jacobian_ns_per_config", "frame-jacobian"),
]
print(f"{'ns':28} {'default':>9} {'native':>9}   {'Pinocchio':>22} {'ratio def':>9} {'ratio nat':>9}")
for what, key, variant in rows:
    a, b = d[key], n[key]
    line = f"{what:28} {a:9.1f} {b:9.1f}"
    if variant in p:
        line += f"   {variant:>12} {p[variant]:9.1f} {p[variant] / a:8.2f}x {p[variant] / b:8.2f}x"
    print(line)
if "fk" in p:
    print(f"{'(Pinocchio fk alone)':28} {'':9} {'':9}   {'fk':>12} {p['fk']:9.1f}")
one, two = d["batch_ee_ns_per_config"], d["batch_ee_ns_per_config_all_threads"]
print(f"batch scaling on {d['threads']} threads: {one / two:.2f}x (default), "
      f"{n['batch_ee_ns_per_config'] / n['batch_ee_ns_per_config_all_threads']:.2f}x (native)")
EOF
done
# The two-thread target is for batches of 10^5 configurations and more.
big=131072
"$target/release/fwdkin" bench "${robots[0]}" --configs $big --reps 11 --format json "$@" | python3 -c '
import json, sys
d = json.load(sys.stdin)
one, all_, model, n, t = (d[k] for k in ["batch_ee_ns_per_config", "batch_ee_ns_per_config_all_threads", "model", "configs", "threads"])
print(f"== {model}, {n} configurations, default build: batch ee {one:.1f} ns on 1 thread, "
      f"{all_:.1f} ns on {t}: {one / all_:.2f}x the throughput")'
