#!/usr/bin/env bash
# Before/after speed of a change, as issue 17 asked for it: bench_pair_loops and bench_step of
# commit BEFORE (default: 9f85a0d, the tree before issue 17's work) and of the working tree,
# each benchmark of FILTER_PAIR / FILTER_STEP run alternately ROUNDS times (before, after,
# before, ...), seconds apart, so that both sides sample the same minutes of a machine whose
# speed drifts by 10-15 % over minutes (docs/performance-notes.md); prints after/before of the
# items per second, the median over the rounds, per benchmark. On a quiet machine:
#   bash docs/before-after.sh [BEFORE] [ROUNDS]
#   bash docs/before-after.sh --table DIR   # only the tables, from the JSON of an earlier run
# JSON in OUT (default build/before-after/json); docs/data/bench/before-after/ holds the run
# that docs/performance.md, "Issue 17: before and after", reports (its tables are
# `--table docs/data/bench/before-after`).
set -euo pipefail
cd "$(dirname "$0")/.."

# tables DIR: after/before of the items per second, per benchmark the median over the rounds
tables() {
  python3 - "$1" <<'PY'
import collections, glob, json, statistics, sys
for file in ("bench_pair_loops", "bench_step"):
    runs = collections.defaultdict(lambda: collections.defaultdict(dict))
    for f in glob.glob(f"{sys.argv[1]}/*-{file}-*.json"):
        base = f.rsplit("/", 1)[1][:-5]
        side, rnd = base.split("-", 1)[0], int(base.rsplit("-", 1)[1])
        for b in json.load(open(f))["benchmarks"]:
            if b.get("items_per_second"):
                runs[b["name"]][rnd][side] = b["items_per_second"]
    ratios = []
    print(f"| {file} | after/before (median) | range over rounds | before, after (median k items/s) |\n|---|---|---|---|")
    for name, rounds in sorted(runs.items()):
        r = [d["after"] / d["before"] for d in rounds.values() if len(d) == 2]
        ratios += r
        side = {s: statistics.median(d[s] for d in rounds.values() if s in d) / 1e3
                for s in ("before", "after")}
        print(f"| {name.replace('/manual_time', '')} | {statistics.median(r):.3f} | {min(r):.3f}-{max(r):.3f} | {side['before']:.0f}, {side['after']:.0f} |")
    print(f"| all | {statistics.median(ratios):.3f} (geometric mean {statistics.geometric_mean(ratios):.3f}) | | |\n")
PY
}
if [[ "${1:-}" == "--table" ]]; then
  tables "$2"
  exit 0
fi
before=${1:-9f85a0d}
rounds=${2:-6}
out=${OUT:-build/before-after/json}
tree=build/before-after/tree
filter_pair=${FILTER_PAIR:-'pair_loop/(3d|rz|1d)/(standard|riemann|riemann2)/n:(10000|100000)/eta:120/threads:1'}
filter_step=${FILTER_STEP:-'step/(standard|riemann|standard-leapfrog|riemann-leapfrog)/n:(10000|100000)/eta:120/threads:(1|2)'}
rm -rf "$tree" "$out"
mkdir -p "$out"
git worktree add --detach "$tree" "$before" >/dev/null
trap 'git worktree remove --force "$tree"' EXIT
for side in before after; do
  src=.; [[ $side == before ]] && src=$tree
  cmake -S "$src" -B "build/before-after/$side" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS= \
    -DHVSPH_USE_OPENMP=ON -DHVSPH_BUILD_BENCHMARKS=ON -DHVSPH_BUILD_TESTS=OFF \
    -DHVSPH_BUILD_EXAMPLES=OFF >/dev/null
  cmake --build "build/before-after/$side" -j 2 --target bench_pair_loops bench_step >/dev/null
done
export OMP_NUM_THREADS=2 OMP_PROC_BIND=close OMP_PLACES=cores
for r in $(seq 1 "$rounds"); do
  for side in before after; do
    build/before-after/$side/bench/bench_pair_loops --benchmark_min_time=0.2 \
      --benchmark_filter="$filter_pair" --benchmark_out="$out/$side-bench_pair_loops-$r.json" \
      --benchmark_out_format=json >/dev/null
    build/before-after/$side/bench/bench_step --benchmark_min_time=0.2 \
      --benchmark_filter="$filter_step" --benchmark_out="$out/$side-bench_step-$r.json" \
      --benchmark_out_format=json >/dev/null
  done
done
tables "$out"
