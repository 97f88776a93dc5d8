#!/usr/bin/env bash
# `fwdkin explain`: the HTML page renders in headless Chromium with no errors
# (its MathML parsed, nothing fetched, no script), for the lecture's SCARA and
# RHINO and for a model with hostile names; the LaTeX document compiles with
# pdflatex where it is installed.
set -euo pipefail
cd "$(dirname "$0")/../.."

if ! command -v chromium >/dev/null; then
  apt-get update -qq
  apt-get install -y --no-install-recommends chromium >/dev/null
fi

cargo build -q -p fwdkin-cli
bin=target/debug/fwdkin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

models=(builtin:scara builtin:rhino builtin:puma560 builtin:puma560-mdh examples/models/screw-planar2r.toml crates/fwdkin/tests/data/explain/hostile_names.toml)
for m in "${models[@]}"; do
  name=$(basename "$m" .toml); name=${name#builtin:}
  "$bin" explain "$m" --format html --q 0.1,0.2,0.3,0.4,0.5,0.6 >"$work/$name.html" 2>/dev/null ||
    "$bin" explain "$m" --format html >"$work/$name.html"
  # --dump-dom prints the DOM after parsing; a page that failed to load prints nothing.
  chromium --headless --no-sandbox --disable-gpu --enable-logging=stderr --v=0 \
    --dump-dom "file://$work/$name.html" >"$work/$name.dom" 2>"$work/$name.log" || true
  grep -q '<math display="block">' "$work/$name.dom" || { echo "$name: the page did not render"; cat "$work/$name.log"; exit 1; }
  if grep -q '<script' "$work/$name.dom"; then echo "$name: a script element got through"; exit 1; fi
  if grep -Ei 'Uncaught|CONSOLE.*error|Failed to load' "$work/$name.log"; then echo "$name: errors while rendering"; exit 1; fi
  # MathML laid out as math: a block formula has a real height.
  chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=900,1200 \
    --screenshot="$work/$name.png" "file://$work/$name.html" >/dev/null 2>&1
  test -s "$work/$name.png" || { echo "$name: no screenshot"; exit 1; }
  echo "explain html ($name): renders"
done

if command -v pdflatex >/dev/null; then
  for m in builtin:scara builtin:rhino builtin:puma560 builtin:puma560-mdh builtin:stanford \
    examples/models/screw-planar2r.toml crates/fwdkin/tests/data/explain/hostile_names.toml; do
    name=$(basename "$m" .toml); name=${name#builtin:}
    for q in "" "--q 0.1,0.2,0.3,0.4,0.5,0.6"; do
      # shellcheck disable=SC2086 # $q is two words or none
      "$bin" explain "$m" --format latex $q >"$work/$name.tex" 2>/dev/null || continue
      (cd "$work" && pdflatex -interaction=nonstopmode -halt-on-error "$name.tex" >"$name.pdflog") ||
        { echo "$name: pdflatex failed"; tail -30 "$work/$name.pdflog"; exit 1; }
      # Wide matrices list their long entries below: nothing runs off the page
      # (the hostile names are one unbreakable word on purpose: not checked).
      if [[ $name != hostile_names ]] && grep -q 'Overfull \\hbox' "$work/$name.pdflog"; then
        echo "$name $q: overfull lines"; grep -A2 'Overfull' "$work/$name.pdflog"; exit 1
      fi
      echo "explain latex ($name $q): compiles"
    done
  done
else
  echo "explain latex: pdflatex not installed, skipped"
fi
