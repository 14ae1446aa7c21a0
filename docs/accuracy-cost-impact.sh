#!/usr/bin/env bash
# Regenerates the impact half of docs/accuracy-cost.md (issue 18): error against wall time for
# every scheme of the plate-impact and debris-cloud programs.
# - plate 6061-T6 on 6061-T6 at 6.7 km/s, 100 to 800 particles across the target: the plateau
#   pressure's error against the exact impact on the two Hugoniots;
# - Piekutowski's 4-1289 and 4-1291 (debris_cloud), RZ at 0.4 / 0.2 / 0.1 mm and 3D at
#   0.8 / 0.4 mm: the largest of the six characteristic-velocity errors against the experiment.
# Two threads (OMP_NUM_THREADS=2, the programs' use), nothing else running. Results go to
# docs/data/accuracy-cost-impact/ (one JSON file a run); docs/accuracy-cost-impact.py writes the
# tables into docs/accuracy-cost-impact.md, and the plot data and gnuplot script. Run from the
# repository root after building the release preset:
#   cmake --preset release
#   cmake --build --preset release -j2 --target plate_impact debris_cloud
#   bash docs/accuracy-cost-impact.sh && python3 docs/accuracy-cost-impact.py
#   gnuplot docs/data/accuracy-cost-impact/plot.gp
set -euo pipefail
bin=${BIN:-build/release/examples}
out=docs/data/accuracy-cost-impact
mkdir -p "$out"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}

# A run whose result is already there is skipped (delete the directory to start afresh); a run
# that fails or takes longer than LIMIT seconds (default 600) leaves a record saying so, which
# docs/accuracy-cost-impact.py lists.
limit=${LIMIT:-600}
limited() {  # limited <result file> <what> <command...>: 0 if the command ran, else a record
  local file=$1 what=$2 status=0
  shift 2
  timeout "$limit" "$@" || status=$?
  [ "$status" = 0 ] && return 0
  printf '{"failed": "%s", "exit_status": %d, "limit_s": %d}\n' "$what" "$status" "$limit" > "$file"
  return 1
}
for scheme in standard riemann riemann-kc riemann2 riemann-sum riemann-hybrid-nc \
    riemann-hybrid-cd; do
  for n in 100 200 400 800; do
    file="$out/plate-6.7-$scheme-$n.json"
    [ -e "$file" ] && continue
    limited "$file" "plate_impact $scheme $n" "$bin/plate_impact" --velocity 6.7 \
      --particles "$n" --interaction "$scheme" --json > "$file.part" && mv "$file.part" "$file"
    rm -f "$file.part"
  done
done

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
debris() {  # debris <shot> <geometry> <spacing> <scheme>
  local name="$1-$2-$4-$3"
  local file="$out/debris-$name.json"
  [ -e "$file" ] && return
  limited "$file" "debris_cloud $1 $2 $3 $4" "$bin/debris_cloud" --quiet --overwrite \
    --case "$1" --geometry "$2" --spacing "$3" --interaction "$4" \
    --output-dir "$scratch/$name" > /dev/null && cp "$scratch/$name/summary.json" "$file"
  rm -rf "${scratch:?}/$name"
}
for scheme in standard riemann riemann-nc riemann-kc-nc riemann2-nc riemann-hybrid-nc; do
  for shot in 4-1289 4-1291; do
    for spacing in 0.4 0.2 0.1; do debris "$shot" rz "$spacing" "$scheme"; done
    for spacing in 0.8 0.4; do debris "$shot" 3d "$spacing" "$scheme"; done
  done
done
