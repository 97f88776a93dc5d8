#!/bin/sh
# Draws the pictures of docs/img/ with the fwdkin command itself, into a
# scratch folder, so that a run never writes over the committed pictures.
#
# Usage (from the repository root; builds in release mode):
#   docs/make-images.sh [OUT]        # OUT defaults to target/images
# Then compare, and to update the committed pictures:
#   cp target/images/*.png target/images/*.svg target/images/*.txt docs/img/
#
# The committed PNGs are palette-quantised with pngquant (Debian package
# pngquant; visually lossless, about 4x smaller). Without pngquant the script
# stops rather than leave larger, unquantised files to be committed; set
# FWDKIN_NO_PNGQUANT=1 to draw them anyway (for a look, not for committing).
set -eu
out=${1:-target/images}
if ! command -v pngquant >/dev/null 2>&1 && [ "${FWDKIN_NO_PNGQUANT:-}" != 1 ]; then
    echo "make-images: pngquant not found (apt-get install pngquant), or set FWDKIN_NO_PNGQUANT=1" >&2
    exit 1
fi
cargo build --release -q -p fwdkin-cli
fwdkin=target/release/fwdkin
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

if command -v pngquant >/dev/null 2>&1; then
    for f in "$out"/*.png; do
        pngquant --quality 70-95 --speed 1 --force --output "$f" "$f"
    done
fi
echo "make-images: pictures in $out; to update the committed ones: cp $out/* docs/img/"
