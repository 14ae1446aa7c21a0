#!/usr/bin/env bash
# The MPI domain across ranks (issue 20; docs/performance.md, "Across ranks"):
#
#   bench/mpi-scaling.sh [BUILD]
#
# BUILD (default build/mpi) is a build folder of this repository configured with HVSPH_MPI=ON
# and the release flags (cmake --preset release -B build/mpi -DHVSPH_MPI=ON), in which it builds
# the target mpi_scaling (bench/mpi_scaling.cpp). Then, each rank on one OpenMP thread:
#   1. reproducibility: the digest of every particle's final state, which must be the same at
#      1, 2, 3 and 4 ranks (oversubscribed past the cores) in the reproducible mode, for the RZ
#      debris cloud 4-1289 at 0.4 mm (600 steps, past t_end), the 3D one at 0.8 mm (1000 steps: the
#      cloud expands to 13 us) and the 3D Sedov blast on SPH-EXA's 50³ lattice (20 steps); with
#      every id once, the mass change and the momentum change of each run;
#   2. speed: 3D 4-1289 at 0.4 mm, 40 steps after first contact, interleaved REPEATS times (3):
#      one process, 1 and 2 ranks in the fastest and in the reproducible mode; the median of each,
#      and the per-rank particles, halo and pairs the scaling model rests on;
#   3. the ranks each rank exchanges its halo with (oversubscribed, so not timed): the 3D Sedov
#      lattice (a cube, the scaling model's geometry) on 4 to 64 ranks, 1 step, and 3D 4-1289 at
#      0.4 mm on 4 to 32, 5 steps after first contact.
# The load average is printed first; run it on a quiet machine.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${1:-build/mpi}"
repeats="${REPEATS:-3}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake --preset release -B "$build" -DHVSPH_MPI=ON -DHVSPH_BUILD_TESTS=OFF \
    -DHVSPH_BUILD_EXAMPLES=OFF > /dev/null
fi
cmake --build "$build" --target mpi_scaling -j 2 > /dev/null
program="$build/bench/mpi_scaling"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # (the CI runs as root)
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
out="$(mktemp)"
trap 'rm -f "$out"' EXIT

echo "1. reproducible mode: the final state's digest at 1 to 4 ranks"
for run in "--scene cloud --geometry rz --spacing 0.4 --steps 600" \
           "--scene cloud --geometry 3d --spacing 0.8 --steps 1000" \
           "--scene sedov --steps 20"; do
  for ranks in 1 2 3 4; do
    # shellcheck disable=SC2086
    mpirun --oversubscribe -n "$ranks" "$program" --mode reproducible $run >> "$out"
  done
done
python3 - "$out" <<'PY'
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
print("| scene | particles | steps | ranks | digest | every id once | mass change | momentum change | rebalances | worst max/mean pairs after a rebalance |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    name = f"{r['scene']} {r['geometry']}" + (f" {r['spacing_mm']} mm" if r['scene'] == 'cloud' else "")
    print(f"| {name} | {r['particles']} | {r['steps']} | {r['ranks']} | {r['digest']} | {r['ids_each_once']} | "
          f"{r['mass_change']:.1e} | {r['momentum_change']:.1e} | {r['rebalances']:.0f} | {r['worst_pair_imbalance_after_rebalance']:.3f} |")
groups = {}
for r in rows:
    groups.setdefault((r['scene'], r['geometry'], r['spacing_mm']), set()).add(r['digest'])
same = all(len(d) == 1 for d in groups.values())
print("the same digest at every rank count:", "yes" if same else "NO")
PY
: > "$out"

echo "2. speed: 3D 4-1289 at 0.4 mm, 40 steps, interleaved $repeats times"
for _ in $(seq "$repeats"); do
  for config in "1 one-process" "1 fastest" "2 fastest" "1 reproducible" "2 reproducible"; do
    set -- $config
    mpirun -n "$1" "$program" --mode "$2" --scene cloud --geometry 3d --spacing 0.4 \
      --steps 40 >> "$out"
  done
done
python3 - "$out" <<'PY'
import json, statistics, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
runs = {}
for r in rows:
    runs.setdefault((r['mode'], r['ranks']), []).append(r)
median = {k: statistics.median(x['wall_s'] for x in v) for k, v in runs.items()}
print("| mode | ranks | wall s (median) | particle·steps/s | against 1 rank of the mode | per rank: particles, halo, pairs |")
print("|---|---|---|---|---|---|")
for (mode, ranks), v in runs.items():
    r = v[0]
    base = median.get((mode, 1), median[(mode, ranks)])
    ranks_text = "; ".join(f"{p['particles']:.0f}, {p['halo']:.0f}, {p['pairs']:.0f}" for p in r['per_rank'])
    print(f"| {mode} | {ranks} | {median[(mode, ranks)]:.3f} | {r['particles'] * r['steps'] / median[(mode, ranks)]:.3g} | "
          f"{base / median[(mode, ranks)]:.2f}x | {ranks_text} |")
print(f"fastest on 1 rank / one process: {median[('fastest', 1)] / median[('one-process', 1)]:.3f}; "
      f"reproducible / fastest on 1 rank: {median[('reproducible', 1)] / median[('fastest', 1)]:.2f}")
PY
: > "$out"

echo "3. the ranks a rank exchanges its halo with (the mean over the ranks, and the most)"
for ranks in 4 8 16 32 64; do
  mpirun --oversubscribe -n "$ranks" "$program" --mode fastest --scene sedov --steps 1 >> "$out"
done
for ranks in 4 8 16 32; do
  mpirun --oversubscribe -n "$ranks" "$program" --mode fastest --scene cloud --geometry 3d \
    --spacing 0.4 --steps 5 >> "$out"
done
python3 - "$out" <<'PY'
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
print("| scene | particles | ranks | halo ranks: mean, most | particles a rank | halo a rank (mean) |")
print("|---|---|---|---|---|---|")
for r in rows:
    name = f"{r['scene']} {r['geometry']}" + (f" {r['spacing_mm']} mm" if r['scene'] == 'cloud' else "")
    per = r['per_rank']
    mean = sum(p['halo_ranks'] for p in per) / len(per)
    most = max(p['most_halo_ranks'] for p in per)
    print(f"| {name} | {r['particles']} | {r['ranks']} | {mean:.1f}, {most:.0f} | "
          f"{r['particles'] / r['ranks']:.0f} | {sum(p['halo'] for p in per) / len(per):.0f} |")
PY
