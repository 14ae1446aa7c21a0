#!/usr/bin/env bash
# The colliding elastic rings of docs/validation.md ("Strength", issue 19): colliding_rings at its
# default spacing (4392 particles) with Monaghan's artificial stress to t = 4e-4 s, past the
# rebound, and without it to 1.6e-4 s, where the tensile instability has broken the rings; each
# prints its JSON line, and its four pictures (one frame) go to docs/images/rings-*-<k>.png. Run
# from the repository root after `cmake --preset release && cmake --build --preset release -j2
# --target colliding_rings`; about 4 minutes on one core. optipng shrinks the files where present.
set -euo pipefail
bin=build/release/examples
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
shrink() { if command -v optipng > /dev/null; then optipng -quiet -o1 "$1"; fi; }
OMP_NUM_THREADS=1 "$bin/colliding_rings" --json --output-dir "$out/cured"
OMP_NUM_THREADS=1 "$bin/colliding_rings" --json --epsilon 0 --t-end 1.6e-4 --output-dir "$out/clumped"
for run in cured clumped; do
  for k in 1 2 3 4; do
    cp "$out/$run/rings_$k.png" "docs/images/rings-$run-$k.png"
    shrink "docs/images/rings-$run-$k.png"
  done
done
