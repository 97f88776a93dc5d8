#!/bin/sh
# Regenerates the pictures in docs/img/ with the fwdkin command itself.
# Usage: docs/make-images.sh   (from the repository root; builds in release mode)
set -eu
cargo build --release -q -p fwdkin-cli
fwdkin=target/release/fwdkin
out=docs/img
mkdir -p "$out"

# Workspaces of the classic arms (1M random samples, seed 0).
for arm in planar2r cartesian cylindrical spherical scara anthropomorphic puma560; do
    $fwdkin workspace builtin:$arm --samples 1000000 --seed 0 --quiet \
        --plot "$out/workspace-$arm.png" > "$out/workspace-$arm.txt"
done
# The textbook figure: a 2R arm's rectangle of limits and the region it maps to.
$fwdkin workspace builtin:planar2r --samples 1000000 --quiet --range q1=-1:1.5 --range q2=0.3:2.6 \
    --plot "$out/workspace-planar2r-limits.png" > "$out/workspace-planar2r-limits.txt"

# The robots themselves.
$fwdkin plot builtin:puma560 --q 0,0.6,-1.2,0,0.5,0 --out "$out/robot-puma560.png"
$fwdkin plot builtin:scara --q 0.5,-1.0,0.1,0 --view xy --out "$out/robot-scara-xy.png"
$fwdkin plot builtin:stanford --q 0.3,1.0,0.4,0,0.6,0 --out "$out/robot-stanford.svg"

# Palette-quantise the PNGs (visually lossless, about 4x smaller) when pngquant is installed
# (Debian package pngquant).
if command -v pngquant >/dev/null 2>&1; then
    for f in "$out"/*.png; do
        pngquant --quality 70-95 --speed 1 --force --output "$f" "$f"
    done
fi
