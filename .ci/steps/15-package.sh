#!/usr/bin/env bash
# Every publishable crate of the workspace packages for crates.io
# (`cargo package --no-verify`: the tarball cargo publish would upload; the
# full build of the packaged sources is `cargo package` without the flag) and
# carries what crates.io shows: description, licence with its texts, README,
# keywords (at most 5), categories (crates.io slugs), versions on its path
# dependencies, no placeholder URL, under crates.io's 10 MB limit.
# A workspace member with `publish = false` (the fuzz harness) is skipped;
# crates/fwdkin-py is outside the workspace and must say `publish = false`
# (it is published to PyPI by maturin, not to crates.io).
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
target=${CARGO_TARGET_DIR:-target}

fail() {
  echo "15-package: $*" >&2
  exit 1
}

# One line per publishable member: name, version, problems (if any), tab-separated.
report=$(cargo metadata --no-deps --format-version 1 | python3 -c '
import json, re, sys
# The crates.io category slugs fwdkin may use (https://crates.io/category_slugs).
SLUGS = {"science::robotics", "science", "mathematics", "simulation", "parser-implementations",
         "command-line-utilities", "visualization", "graphics", "rendering", "encoding",
         "development-tools", "no-std", "algorithms", "hardware-support", "concurrency"}
meta = json.load(sys.stdin)
for p in meta["packages"]:
    if p["publish"] == []:
        continue
    bad = []
    for field in ("description", "license", "readme"):
        if not p.get(field):
            bad.append("no " + field)
    kw = p.get("keywords") or []
    if not 1 <= len(kw) <= 5:
        bad.append("%d keywords (crates.io takes 1 to 5)" % len(kw))
    bad += ["keyword %r is not a crates.io keyword" % k for k in kw
            if not re.fullmatch(r"[a-zA-Z][a-zA-Z0-9_+-]{0,19}", k)]
    cats = p.get("categories") or []
    if not 1 <= len(cats) <= 5:
        bad.append("%d categories (crates.io takes 1 to 5)" % len(cats))
    bad += ["category %r is not a crates.io slug" % c for c in cats if c not in SLUGS]
    for field in ("repository", "homepage", "documentation"):
        url = p.get(field) or ""
        if re.search(r"example\.(invalid|com|org)|localhost|TODO|FIXME", url):
            bad.append("placeholder %s %s" % (field, url))
    bad += ["path dependency %s has no version" % d["name"] for d in p["dependencies"]
            if d.get("path") and d["kind"] != "dev" and not d.get("req", "*").strip("*")]
    print(p["name"] + "\t" + p["version"] + "\t" + "; ".join(bad))
')
[ -n "$report" ] || fail "no publishable crate in the workspace"
problems=$(printf '%s\n' "$report" | awk -F'\t' '$3 != "" { print $1 ": " $3 }')
[ -z "$problems" ] || fail "$problems"

packages=()
crates=()
while IFS=$'\t' read -r name version _; do
  packages+=(-p "$name")
  crates+=("$name-$version")
done <<<"$report"

# The files each crate carries: its README and both licence texts.
for arg in "${packages[@]}"; do
  [ "$arg" = -p ] && continue
  list=$(cargo package --allow-dirty --list -p "$arg")
  for f in README.md LICENSE-MIT LICENSE-APACHE; do
    grep -qx "$f" <<<"$list" || fail "$arg: the package lacks $f"
  done
done

cargo package --allow-dirty --no-verify "${packages[@]}"
for name in "${crates[@]}"; do
  crate="$target/package/$name.crate"
  size=$(stat -c %s "$crate")
  [ "$size" -lt 10000000 ] || fail "$crate is $size bytes: crates.io takes at most 10 MB"
  echo "15-package: $crate: $size bytes"
done

grep -q '^publish = false' crates/fwdkin-py/Cargo.toml ||
  fail "crates/fwdkin-py/Cargo.toml must say publish = false (it goes to PyPI)"
echo "15-package: every publishable crate packages"
