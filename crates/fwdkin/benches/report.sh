#!/usr/bin/env bash
# Re-runs the performance figures of the README (section "Performance"):
# `fwdkin bench` of the default build (`cargo build --release`) and of the native
# build (-C target-cpu=native) on Panda, UR5 and the 32-DOF humanoid, each robot
# followed at once by Pinocchio on the same URDF ($PINOCCHIO, or
# ../shared/bench/pinocchio/compare.sh; optional), with the frame fwdkin's bench
# takes the Jacobian of as Pinocchio's check link, so both time the same Jacobian,
# and Pinocchio's buildModelFromUrdf timed like `fwdkin bench`'s `load_us` (at
# least 10 loads and 0.2 s, from Python: $WORK/venv/bin/python, the venv
# compare.sh makes, WORK=${WORK:-/tmp/pinocchio-compare}; one Python call adds
# about a microsecond to loads of tens to hundreds).
# Prints one table per robot: fwdkin default, fwdkin native, Pinocchio, and
# Pinocchio's time over fwdkin's (the ratio: > 1 means fwdkin is faster); with
# --markdown, instead, the README's figures table (every robot in one table:
# fwdkin default, native, Pinocchio, ratio default).
#   crates/fwdkin/benches/report.sh [--markdown] [--statistic min]   (other arguments go to `fwdkin bench`)
# BUILD=0 skips the two cargo builds (binaries already built).
set -euo pipefail
cd "$(dirname "$0")/../../.."
data=crates/fwdkin/tests/data
robots=("$data/urdf/panda_nomimic.urdf" "$data/robots/ur5.urdf" "$data/urdf/humanoid32.urdf")
target=${CARGO_TARGET_DIR:-target}
markdown=0
args=()
for a in "$@"; do
  if [ "$a" = --markdown ]; then markdown=1; else args+=("$a"); fi
done
set -- ${args[@]+"${args[@]}"}
cpu=$(lscpu | grep 'Model name' | sed 's/Model name: *//' || true)
when="$(date -u '+%Y-%m-%d %H:%M UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg) at the start"
if [ "${BUILD:-1}" != 0 ]; then
  cargo build --release -q -p fwdkin-cli
  CARGO_TARGET_DIR=$target/native RUSTFLAGS="-C target-cpu=native" cargo build --release -q -p fwdkin-cli
fi
pin=
for p in "${PINOCCHIO:-}" ../shared/bench/pinocchio/compare.sh ../../shared/bench/pinocchio/compare.sh; do
  if [ -n "$p" ] && [ -x "$p" ]; then pin=$p; break; fi
done
WORK=${WORK:-/tmp/pinocchio-compare}
export WORK
stat=median
for a in "$@"; do if [ "$a" = min ]; then stat=min; fi; done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in "${robots[@]}"; do
  name=$(basename "$r" .urdf)
  "$target/release/fwdkin" bench "$r" --configs 4096 --reps 21 --format json --quiet "$@" >"$tmp/$name.default.json"
  "$target/native/release/fwdkin" bench "$r" --configs 4096 --reps 21 --format json --quiet "$@" >"$tmp/$name.native.json"
  frame=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["jacobian_frame"])' "$tmp/$name.default.json")
  : >"$tmp/$name.pin.json"
  if [ -n "$pin" ]; then
    "$pin" "$r" "$frame" >"$tmp/$name.pin.json"
    "$WORK/venv/bin/python" - "$r" >>"$tmp/$name.pin.json" <<'EOF'
# buildModelFromUrdf, as `fwdkin bench` times load_us: at least 10 loads and 0.2 s.
import json, sys, time
import pinocchio
samples, start = [], time.perf_counter()
while True:
    t = time.perf_counter()
    pinocchio.buildModelFromUrdf(sys.argv[1])
    samples.append((time.perf_counter() - t) * 1e6)
    elapsed = time.perf_counter() - start
    if (len(samples) >= 10 and elapsed >= 0.2) or elapsed >= 2.0:
        break
samples.sort()
print(json.dumps({"variant": "load", "us_median": samples[len(samples) // 2], "us_min": samples[0]}))
EOF
  fi
done
python3 - "$markdown" "$stat" "$tmp" "$cpu" "$when" "${robots[@]}" <<'EOF'
import json, os, sys
markdown, stat, tmp, cpu, when = sys.argv[1:6]
names = [os.path.basename(r)[:-5] for r in sys.argv[6:]]
shown = {"panda_nomimic": "Panda", "ur5": "UR5", "humanoid32": "humanoid"}

def read(name):
    d = json.load(open(f"{tmp}/{name}.default.json"))
    n = json.load(open(f"{tmp}/{name}.native.json"))
    p = {}
    for line in open(f"{tmp}/{name}.pin.json"):
        v = json.loads(line)
        if "ns_median" in v:
            p[v["variant"]] = v["ns_" + stat]
        elif v.get("variant") == "load":
            p["load"] = v["us_" + stat]
    return d, n, p

def rows(d):  # (what, fwdkin key, Pinocchio variant it is compared with, unit)
    return [
        ("single, all frames", "single_all_frames_ns", "fk+frames", "ns"),
        ("batch ee poses, 1 thread", "batch_ee_ns_per_config", "fk", "ns"),
        (f"batch ee poses, {d['threads']} threads", "batch_ee_ns_per_config_all_threads", None, "ns"),
        ("Jacobian", "jacobian_ns", "frame-jacobian", "ns"),
        ("FK + Jacobian", "fk_jacobian_ns", "joint-jacobians+get", "ns"),
        ("batch Jacobian, 1 thread", "batch_jacobian_ns_per_config", "frame-jacobian", "ns"),
        ("load (file to model)", "load_us", "load", "µs"),
    ]

results = {name: read(name) for name in names}
if markdown == "1":
    d0 = results[names[0]][0]
    print(f"`{cpu}`, {when}; {stat} of {d0['reps']} runs (load: of ≥ 10 loads); "
          f"isa {d0['isa']} (default build), {results[names[0]][1]['isa']} (native). Pinocchio 4.1: "
          "forwardKinematics + updateFramePlacements (single), forwardKinematics (batch), "
          "computeFrameJacobian LOCAL_WORLD_ALIGNED (Jacobian, batch Jacobian), "
          "computeJointJacobians + getFrameJacobian (FK + Jacobian), buildModelFromUrdf (load); "
          "ratio = Pinocchio / fwdkin default (> 1: fwdkin faster).")
    print()
    head = "| ns per configuration (load: µs) |"
    rule = "|---|"
    for name in names:
        d = results[name][0]
        s = shown.get(name, name)
        head += f" {s} default | {s} native | {s} Pinocchio | {s} ratio |"
        rule += "---:|---:|---:|---:|"
    print(head)
    print(rule)
    for k, (what, key, variant, unit) in enumerate(rows(d0)):
        line = f"| {what} |"
        for name in names:
            d, n, p = results[name]
            a, b = d[key], n[key]
            if variant in p:
                line += f" {a:.0f} | {b:.0f} | {p[variant]:.0f} | {p[variant] / a:.2f}× |"
            else:
                line += f" {a:.0f} | {b:.0f} | — | — |"
        print(line)
    sys.exit(0)
print(f"{cpu}; {when}")
for name in names:
    d, n, p = results[name]
    print(f"== {name}: {d['dof']} DOF, {d['frames']} frames, Jacobian of {d['jacobian_frame']}, "
          f"{stat} of {d['reps']} runs; isa {d['isa']} (default build), {n['isa']} (native)")
    print(f"{'ns (load: µs)':28} {'default':>9} {'native':>9}   {'Pinocchio':>22} {'ratio def':>9} {'ratio nat':>9}")
    for what, key, variant, unit in rows(d):
        a, b = d[key], n[key]
        line = f"{what:28} {a:9.1f} {b:9.1f}"
        if variant in p:
            label = "buildModel" if variant == "load" else variant
            line += f"   {label:>12} {p[variant]:9.1f} {p[variant] / a:8.2f}x {p[variant] / b:8.2f}x"
        print(line)
    if "fk" in p:
        print(f"{'(Pinocchio fk alone)':28} {'':9} {'':9}   {'fk':>12} {p['fk']:9.1f}")
    one, two = d["batch_ee_ns_per_config"], d["batch_ee_ns_per_config_all_threads"]
    print(f"batch scaling on {d['threads']} threads: {one / two:.2f}x (default), "
          f"{n['batch_ee_ns_per_config'] / n['batch_ee_ns_per_config_all_threads']:.2f}x (native)")
EOF
# The two-thread target is for batches of 10^5 configurations and more.
big=131072
"$target/release/fwdkin" bench "${robots[0]}" --configs $big --reps 11 --format json --quiet "$@" | python3 -c '
import json, sys
d = json.load(sys.stdin)
one, all_, model, n, t = (d[k] for k in ["batch_ee_ns_per_config", "batch_ee_ns_per_config_all_threads", "model", "configs", "threads"])
pre = "\n" if sys.argv[1] == "1" else "== "
print(pre + f"{model}, {n} configurations, default build: batch ee {one:.1f} ns on 1 thread, "
      f"{all_:.1f} ns on {t}: {one / all_:.2f}x the throughput")' "$markdown"
