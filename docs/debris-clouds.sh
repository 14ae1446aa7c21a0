#!/usr/bin/env bash
# Regenerates the debris-cloud results of docs/validation.md: every seed case in RZ at 0.2 mm,
# 4-1289 and 4-1291 with each interaction, the resolution study of 4-1289 (RZ 0.4 / 0.2 /
# 0.1 mm, 3D 0.8 / 0.4 / 0.2 mm), and the leapfrog's runs, on two threads (OMP_NUM_THREADS=2) with nothing else running. Results go to docs/data/debris/<run>/summary.json and the pictures
# to docs/images/debris-<run>.png. Run from the repository root after building the release preset:
#   cmake --preset release && cmake --build --preset release -j2 --target debris_cloud
#   bash docs/debris-clouds.sh && python3 docs/debris-table.py > docs/data/debris/table.md
set -euo pipefail
program=${PROGRAM:-build/release/examples/debris_cloud}
out=docs/data/debris
mkdir -p "$out" docs/images
run() {  # run <name> <options...>
  local name=$1; shift
  "$program" --quiet --overwrite --output-dir "$out/$name" "$@"
  cp "$out/$name/cloud.png" "docs/images/debris-$name.png"
  optipng -quiet -o1 "docs/images/debris-$name.png"  # Debian package optipng: 3 MB -> ~50 kB
  # ParaView files and the uncompressed picture stay out of git
  rm -f "$out/$name"/snapshot_*.vtu "$out/$name/snapshots.pvd" "$out/$name/cloud.png"
}
# The run directories keep the names they were first made under (README.md, "Scheme names"):
# <directory name>:<scheme name>.
for pair in riemann:riemann-nc riemann-kc:riemann-kc-nc riemann2:riemann2-nc \
    riemann-acoustic:riemann standard:standard; do
  dir=${pair%%:*} interaction=${pair#*:}
  run "4-1289-rz-$dir" --case 4-1289 --interaction "$interaction"
  run "4-1291-rz-$dir" --case 4-1291 --interaction "$interaction"
done
# issue 18's riemann-hybrid-nc: the two shots and 4-1289's resolutions
run 4-1289-rz-riemann-hybrid-nc --case 4-1289 --interaction riemann-hybrid-nc
run 4-1291-rz-riemann-hybrid-nc --case 4-1291 --interaction riemann-hybrid-nc
run 4-1289-rz-riemann-hybrid-nc-0.4 --case 4-1289 --spacing 0.4 --interaction riemann-hybrid-nc
run 4-1289-rz-riemann-hybrid-nc-0.1 --case 4-1289 --spacing 0.1 --interaction riemann-hybrid-nc
run 4-1289-3d-riemann-hybrid-nc-0.8 --case 4-1289 --geometry 3d --spacing 0.8 \
  --interaction riemann-hybrid-nc
run 4-1289-3d-riemann-hybrid-nc-0.4 --case 4-1289 --geometry 3d --spacing 0.4 \
  --interaction riemann-hybrid-nc
run 4-1289-3d-riemann-hybrid-nc-0.2 --case 4-1289 --geometry 3d --spacing 0.2 \
  --interaction riemann-hybrid-nc  # 123 024 particles
run formation-rz-riemann --case formation --pictures --interaction riemann-nc
for k in 1 3 5 9; do
  cp "$out/formation-rz-riemann/cloud_000$k.png" "docs/images/debris-formation-$k.png"
  optipng -quiet -o1 "docs/images/debris-formation-$k.png"
done
rm -f "$out"/formation-rz-riemann/cloud_*.png
for c in 4-1353 v3 v8 v10 sphere cylinder rod disk; do
  run "$c-rz-riemann" --case "$c" --interaction riemann-nc
done
run 4-1289-rz-riemann-0.4 --case 4-1289 --spacing 0.4 --interaction riemann-nc
run 4-1289-rz-riemann-0.1 --case 4-1289 --spacing 0.1 --interaction riemann-nc
run 4-1289-rz-riemann-0.8 --case 4-1289 --spacing 0.8 --interaction riemann-nc
run 4-1289-3d-riemann-0.8 --case 4-1289 --geometry 3d --spacing 0.8 --interaction riemann-nc
run 4-1289-3d-riemann-0.4 --case 4-1289 --geometry 3d --spacing 0.4 --interaction riemann-nc
run 4-1289-3d-riemann-0.2 --case 4-1289 --geometry 3d --spacing 0.2 --interaction riemann-nc  # 123 024 particles
# the leapfrog (one rate evaluation a step) against SSP-RK2
run 4-1289-rz-riemann-leapfrog --case 4-1289 --integrator leapfrog --interaction riemann-nc
run 4-1291-rz-riemann-leapfrog --case 4-1291 --integrator leapfrog --interaction riemann-nc
run 4-1289-3d-riemann-leapfrog-0.4 --case 4-1289 --geometry 3d --spacing 0.4 --integrator leapfrog --interaction riemann-nc
run 4-1289-3d-riemann-leapfrog-0.2 --case 4-1289 --geometry 3d --spacing 0.2 --integrator leapfrog --interaction riemann-nc
