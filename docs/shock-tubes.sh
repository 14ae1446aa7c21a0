#!/usr/bin/env bash
# Runs every shock-tube case with every interaction at its default size and prints the markdown
# table of docs/validation.md. From the repository root, after building the release preset:
#   bash docs/shock-tubes.sh > /tmp/table.md
set -euo pipefail
exe=${1:-build/release/examples/shock_tube}
echo "| case | interaction | N | L1 ρ | L1 u | L1 p | steps | wall s | energy drift |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|"
for c in sod seed seed-kbar 123 blast-left leblanc; do
  for i in standard riemann riemann-kc riemann2; do
    OMP_NUM_THREADS=1 "$exe" --case "$c" --interaction "$i" --json | python3 -c '
import json, sys
r = json.load(sys.stdin)
print("| {case} | {interaction} | {particles} | {l1_rho:.3e} | {l1_u:.3e} | {l1_p:.3e} | {steps} | {wall_seconds:.2f} | {energy_drift:.1e} |".format(**r))'
  done
done
