#!/usr/bin/env bash
# Regenerates the pictures that show the library's plots (issue 22): docs/validation.md's debris
# cloud of 4-1289 in one fixed frame at 1.8, 3.6, 5.4 and 7.2 us (the README demo's run with four
# snapshots, debris_cloud --pictures at 600 pixels wide) and Sod's profile against the exact solution
# (shock_tube --output), and the README's picture (the README demo's cloud.png). Run from the
# repository root after `cmake --preset release && cmake --build --preset release -j2 --target
# debris_cloud shock_tube`; about 20 s. optipng (Debian package) shrinks the files where present.
set -euo pipefail
bin=build/release/examples
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
shrink() { if command -v optipng > /dev/null; then optipng -quiet -o1 "$1"; fi; }

"$bin/debris_cloud" --case 4-1289 --snapshots 4 --pictures --picture-width 600 --quiet \
  --output-dir "$out/series"
for k in 1 2 3 4; do
  cp "$out/series/cloud_000$k.png" "docs/images/series-4-1289-$k.png"
  shrink "docs/images/series-4-1289-$k.png"
done
"$bin/debris_cloud" --quiet --output-dir "$out/demo"
cp "$out/demo/cloud.png" docs/images/debris-4-1289-rz-riemann-hybrid-nc.png
shrink docs/images/debris-4-1289-rz-riemann-hybrid-nc.png
"$bin/shock_tube" --case sod --output "$out/sod.csv" > /dev/null
cp "$out/sod.profile.png" docs/images/profile-sod.png
shrink docs/images/profile-sod.png
