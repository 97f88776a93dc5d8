#!/usr/bin/env bash
# The Python package (crates/fwdkin-py): in a fresh virtual environment,
# install maturin, numpy and pytest from PyPI, lint the binding crate, build
# and install the abi3 wheel with `pip install ./crates/fwdkin-py`, and run
# its pytest suite from outside the source tree (so the installed package is
# what is tested). Needs python3 >= 3.9 with the venv module, and Rust.
# Installs neither Pinocchio nor roboticstoolbox (only the benchmark script's
# own instructions do).
set -euo pipefail
cd "$(dirname "$0")/../.."
root="$PWD"
command -v python3 >/dev/null || { echo "python3 not found" >&2; exit 1; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
python3 -m venv "$scratch/venv"
py="$scratch/venv/bin/python"
"$py" -m pip install --quiet --upgrade pip
"$py" -m pip install --quiet maturin numpy pytest
echo "-- fwdkin-py: cargo fmt --check, clippy"
(cd crates/fwdkin-py && cargo fmt -- --check)
PYO3_PYTHON="$py" cargo clippy --manifest-path crates/fwdkin-py/Cargo.toml --all-targets -- -D warnings
echo "-- fwdkin-py: pip install ./crates/fwdkin-py"
"$py" -m pip install --quiet ./crates/fwdkin-py
cd "$scratch"
"$py" -c "import fwdkin; print(fwdkin.load('builtin:puma560').fk([0]*6))"
echo "-- fwdkin-py: pytest"
"$py" -m pytest -q -p no:cacheprovider "$root/crates/fwdkin-py/tests"
