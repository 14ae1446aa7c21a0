#!/usr/bin/env bash
# Regenerates docs/performance.md (issue 5): builds the benchmarks in Release with the project's
# portable flags (no -march=native), runs every bench/bench_*.cpp study with its JSON output kept
# in docs/data/bench/<name>.json, records the machine, compiler and flags in
# docs/data/bench/machine.txt, and turns them into the tables of docs/performance.md with
# docs/performance-table.py. Run it from anywhere, on a quiet machine (nothing else running:
# the ratios compare runs of one binary on one machine, and the 2-thread runs need both cores):
#   bash docs/performance.sh           # the full study (about 15 minutes on 2 cores)
#   bash docs/performance.sh --quick   # a check that everything runs: small sizes, short runs,
#                                      # results in build/perf/quick/, docs/ untouched
# Environment: BENCHMARKS (a subset to re-run), BUILD_DIR (default build/perf), JOBS (default 2), MIN_TIME (seconds per
# benchmark, default 0.5), REPETITIONS (default 1), INTERLEAVE=1 (Google Benchmark's random
# interleaving of the repetitions, so that the two sides of a ratio sample the same minutes of a
# machine whose speed drifts; the tables then take the medians); for a trial of the full study that leaves
# docs/ alone, OUT_DIR (default docs/data/bench) and TABLE (default docs/performance.md).
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
if [[ "${1:-}" == "--quick" ]]; then quick=1; fi
build=${BUILD_DIR:-build/perf}
jobs=${JOBS:-2}
if ((quick)); then
  out=$build/quick
  table=$build/quick/performance.md
  min_time=${MIN_TIME:-0.01}
  repetitions=1
  # small sizes only: at most 10^4 particles
  filter='-n:(1000000|100000)/'
else
  out=${OUT_DIR:-docs/data/bench}
  table=${TABLE:-docs/performance.md}
  min_time=${MIN_TIME:-0.5}
  repetitions=${REPETITIONS:-1}
  filter=''
fi
interleave=${INTERLEAVE:-0}
mkdir -p "$out"

# BENCHMARKS="bench_a bench_b" re-runs only those (the others' JSON files are kept).
read -r -a benchmarks <<<"${BENCHMARKS:-bench_neighbour bench_pair_loops bench_baseline bench_memory_order bench_step}"

# Portable Release flags: CMAKE_CXX_FLAGS emptied so that no -march=native survives in a cache.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS= \
  -DHVSPH_USE_OPENMP=ON -DHVSPH_BUILD_BENCHMARKS=ON -DHVSPH_BUILD_TESTS=OFF \
  -DHVSPH_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target "${benchmarks[@]}"

# Threads: every benchmark sets its own count (1 or 2, omp_set_num_threads); 2 is the most.
# Bound to cores, the main thread (OpenMP's first) stays on one core for the 1-thread runs.
export OMP_NUM_THREADS=2 OMP_PROC_BIND=close OMP_PLACES=cores

{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "command: bash docs/performance.sh $*"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(
    [[ -n "$(git status --porcelain 2>/dev/null | head -1)" ]] && echo ' (working tree modified)')"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1)"
  echo "cores: $(lscpu | sed -n 's/^Core(s) per socket: *//p' | head -1) per socket," \
    "$(lscpu | sed -n 's/^Socket(s): *//p' | head -1) socket(s)," \
    "$(lscpu | sed -n 's/^Thread(s) per core: *//p' | head -1) thread(s) per core," \
    "$(nproc) CPUs usable"
  for level in L1d L2 L3; do
    echo "$level: $(lscpu | sed -n "s/^$level cache: *//p" | head -1)"
  done
  compiler=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
  echo "compiler: $("${compiler:-c++}" --version | head -1)"
  echo "flags: $(sed -n 's/^CXX_FLAGS = //p' "$build/bench/CMakeFiles/bench_pair_loops.dir/flags.make")"
  echo "defines: $(sed -n 's/^CXX_DEFINES = //p' "$build/bench/CMakeFiles/bench_pair_loops.dir/flags.make")"
  echo "openmp: OMP_NUM_THREADS=$OMP_NUM_THREADS OMP_PROC_BIND=$OMP_PROC_BIND OMP_PLACES=$OMP_PLACES"
  echo "benchmark options: --benchmark_min_time=$min_time --benchmark_repetitions=$repetitions$(
    ((interleave)) && echo ' --benchmark_enable_random_interleaving=true')"
  if ((quick)); then echo "mode: --quick (small sizes, short runs: not for the record)"; fi
} >"$out/machine.txt"
cat "$out/machine.txt"

for name in "${benchmarks[@]}"; do
  echo "== $name"
  args=(--benchmark_min_time="$min_time" --benchmark_repetitions="$repetitions"
        --benchmark_out="$out/$name.json" --benchmark_out_format=json)
  if ((repetitions > 1)); then args+=(--benchmark_report_aggregates_only=true); fi
  if ((interleave)); then args+=(--benchmark_enable_random_interleaving=true); fi
  if [[ -n "$filter" ]]; then args+=(--benchmark_filter="$filter"); fi
  start=$SECONDS
  "$build/bench/$name" "${args[@]}"
  echo "== $name: $((SECONDS - start)) s"
done

python3 docs/performance-table.py "$out" >"$table"
echo "wrote $table"
