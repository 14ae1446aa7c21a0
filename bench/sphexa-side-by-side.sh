#!/usr/bin/env bash
# hvsph and SPH-EXA side by side on SPH-EXA's own 3D Sedov test (issue 21, item 5;
# docs/performance.md, "Side by side with SPH-EXA"):
#
#   bench/sphexa-side-by-side.sh PEER [WORK]
#
# PEER is SPH-EXA's source folder (a checkout of sphexa-org/sphexa) or a git directory of it
# (then its HEAD is extracted with `git archive`). WORK (default: a new mktemp folder under
# /tmp) holds everything built and run; it must lie outside this repository. Nothing of
# SPH-EXA's is written into the repository or into PEER. Given the same WORK again, the builds
# are incremental (nothing to do) and the runs are repeated.
#
# It builds, with the compiler `c++` (CXX to change it):
#   - sphexa-portable: SPH-EXA's `sphexa` app from a copy of PEER in WORK whose top-level
#     CMakeLists.txt has CMAKE_CXX_FLAGS_RELEASE changed from "-O3 -march=native -DNDEBUG" (which
#     it hard-sets) to "-O3 -DNDEBUG", the flags of hvsph's release preset;
#   - sphexa-native: the same from PEER unchanged (its own "-O3 -march=native -DNDEBUG");
#   both Release, CPU only (no CUDA, no HIP, no HDF5: ASCII output), no tests, no analytical
#   solutions;
#   - hvsph: this repository's release preset (CMAKE_BUILD_TYPE=Release: -O3 -DNDEBUG) in
#     WORK/hvsph-build, target sedov_side_by_side (bench/sedov_side_by_side.cpp), from the
#     working tree (the report says when include/, bench/ or the CMake files differ from HEAD)
#     or from the commit HVSPH_COMMIT.
# Then it runs them interleaved, REPEATS times (hvsph's runs, sphexa-portable, sphexa-native),
# each on one OpenMP thread (OMP_NUM_THREADS=1), on the same set-up: 50³ particles on the
# cell-centred lattice of [-0.5, 0.5]³, ρ0 = E = 1, γ = 5/3, e = 1e-8 + E exp(-|x|²/0.1²)/Σ
# (SPH-EXA's `--init sedov -n 50`), about 95 neighbours (hvsph η = 1.42; SPH-EXA's target 100), to
# END_TIME. SPH-EXA runs its `std` propagator (SPHEXA_PROP to change it) with `-s END_TIME` and
# dumps x,y,z,vx,vy,vz,rho,u,m in ASCII at the first state past END_TIME (`-w END_TIME`);
# both codes' final states are measured by the same code, hvsph::measure_sedov with bins of Δ/4
# (sedov_side_by_side measure), against the exact Sedov solution at each state's own time.
#
# Timing: hvsph, the stepping loop (Solver::run_until) on a steady clock; SPH-EXA, the sum of its
# own per-iteration timer ("=== Total time for iteration(k)": force evaluation, observables and
# integration, from the start of computeForces to the end of integrate) over the iterations that
# lead to the dumped state (the dumping iteration, with its file output, not counted). Both
# without the set-up. particle·steps/s/core = particles × steps / seconds / threads (1 thread).
# The load average (uptime) is recorded before every run.
#
# Knobs (environment): END_TIME (0.07), REPEATS (3), HVSPH_RUNS (space-separated
# interaction:integrator pairs, default "standard:ssp_rk2 standard:leapfrog riemann-sum:ssp_rk2";
# standard and riemann-sum are compiled), SPHEXA_PROP (std), JOBS (2, build jobs), CXX (c++),
# PEER_COMMIT (the peer's commit to print when PEER is not a git checkout), HVSPH_COMMIT (build
# hvsph from that commit's files instead of the working tree), REPORT_ONLY=1 (build as needed,
# run nothing, print the report of WORK/results.tsv again).
#
# Needs cmake ≥ 3.25, a C++20 compiler with OpenMP, the MPI development files (Debian:
# libopenmpi-dev) for SPH-EXA, and what hvsph's release preset needs (.ci/install-deps).
set -euo pipefail

usage() {
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
}
[[ $# -ge 1 && $# -le 2 ]] || usage
[[ "$1" == -h || "$1" == --help ]] && usage

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
peer_arg=$(cd "$1" && pwd)
work=${2:-}
if [[ -z "$work" ]]; then
  work=$(mktemp -d "${TMPDIR:-/tmp}/hvsph-sphexa.XXXXXX")
fi
mkdir -p "$work"
work=$(cd "$work" && pwd)
case "$work/" in
  "$repo"/*) echo "sphexa-side-by-side: WORK ($work) must lie outside the repository" >&2; exit 2 ;;
esac

END_TIME=${END_TIME:-0.07}
REPEATS=${REPEATS:-3}
HVSPH_RUNS=${HVSPH_RUNS:-"standard:ssp_rk2 standard:leapfrog riemann-sum:ssp_rk2"}
SPHEXA_PROP=${SPHEXA_PROP:-std}
JOBS=${JOBS:-2}
CXX=${CXX:-c++}
export CXX

log() { echo "[$(date -u +%H:%M:%S)] $*" >&2; }

# --- the peer's source and commit ---------------------------------------------------------
peer_commit=${PEER_COMMIT:-}
if [[ -f "$peer_arg/CMakeLists.txt" ]]; then
  peer_src=$peer_arg
  if [[ -z "$peer_commit" ]]; then
    peer_commit=$(git -C "$peer_src" rev-parse HEAD 2>/dev/null || echo "unknown (not a git checkout; set PEER_COMMIT)")
  fi
elif git --git-dir="$peer_arg" rev-parse --verify -q HEAD >/dev/null; then
  peer_commit=${peer_commit:-$(git --git-dir="$peer_arg" rev-parse HEAD)}
  peer_src=$work/sphexa-src
  if [[ ! -f "$peer_src/CMakeLists.txt" ]]; then
    log "extracting SPH-EXA $peer_commit into $peer_src"
    mkdir -p "$peer_src"
    git --git-dir="$peer_arg" archive HEAD | tar -x -C "$peer_src"
  fi
else
  echo "sphexa-side-by-side: $peer_arg is neither SPH-EXA's source folder nor a git directory" >&2
  exit 2
fi
native_line='set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native -DNDEBUG")'
portable_line='set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")'
if ! grep -qF "$native_line" "$peer_src/CMakeLists.txt"; then
  echo "sphexa-side-by-side: $peer_src/CMakeLists.txt does not set '$native_line';" \
    "the portable build's change would not apply" >&2
  exit 1
fi

# --- builds ------------------------------------------------------------------------------
if ! printf '#include <mpi.h>\nint main() { return 0; }\n' |
  "$CXX" -x c++ - -fsyntax-only $(mpicxx --showme:compile 2>/dev/null) 2>/dev/null; then
  echo "sphexa-side-by-side: no MPI development files (Debian: apt-get install libopenmpi-dev)" >&2
  exit 1
fi

portable_src=$work/sphexa-src-portable
if [[ ! -f "$portable_src/CMakeLists.txt" ]] || ! cmp -s <(sed "s|^$native_line\$|$portable_line|" \
  "$peer_src/CMakeLists.txt") "$portable_src/CMakeLists.txt"; then
  log "copying SPH-EXA into $portable_src (CMAKE_CXX_FLAGS_RELEASE -> -O3 -DNDEBUG)"
  rm -rf "$portable_src"
  mkdir -p "$portable_src"
  tar -C "$peer_src" --exclude=.git -cf - . | tar -C "$portable_src" -xf -
  sed -i "s|^$native_line\$|$portable_line|" "$portable_src/CMakeLists.txt"
  grep -qF "$portable_line" "$portable_src/CMakeLists.txt"
fi

sphexa_options=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX" -DBUILD_TESTING=OFF
  -DBUILD_ANALYTICAL=OFF -DSPH_EXA_WITH_CUDA=OFF -DSPH_EXA_WITH_HIP=OFF -DCSTONE_WITH_CUDA=OFF
  -DCSTONE_WITH_HIP=OFF -DRYOANJI_WITH_CUDA=OFF -DRYOANJI_WITH_HIP=OFF -DSPH_EXA_WITH_H5PART=OFF)
build_sphexa() {  # variant source
  local variant=$1 src=$2 dir=$work/build-$1 start
  start=$(date +%s)
  log "building $variant in $dir"
  cmake -S "$src" -B "$dir" "${sphexa_options[@]}" >"$work/configure-$variant.log" 2>&1 ||
    { tail -30 "$work/configure-$variant.log" >&2; exit 1; }
  cmake --build "$dir" -j "$JOBS" --target sphexa >"$work/build-$variant.log" 2>&1 ||
    { tail -30 "$work/build-$variant.log" >&2; exit 1; }
  log "built $variant in $(($(date +%s) - start)) s"
}
build_sphexa sphexa-portable "$portable_src"
build_sphexa sphexa-native "$peer_src"

# hvsph's source: this working tree, or with HVSPH_COMMIT the files of that commit (extracted
# with git archive, so that edits in progress beside the run do not enter the build).
if [[ -n "${HVSPH_COMMIT:-}" ]]; then
  hvsph_sha=$(git -C "$repo" rev-parse --short "$HVSPH_COMMIT^{commit}")
  hvsph_src=$work/hvsph-src-$hvsph_sha
  hvsph_build=$work/hvsph-build-$hvsph_sha
  if [[ ! -f "$hvsph_src/CMakePresets.json" ]]; then
    mkdir -p "$hvsph_src"
    git -C "$repo" archive "$hvsph_sha" | tar -x -C "$hvsph_src"
  fi
  hvsph_desc="$hvsph_sha (git archive)"
else
  hvsph_src=$repo
  hvsph_build=$work/hvsph-build
  hvsph_desc="$(git -C "$repo" rev-parse --short HEAD) (working tree)"
  if [[ -n "$(git -C "$repo" status --porcelain --untracked-files=no -- include bench CMakeLists.txt cmake)" ]]; then
    hvsph_desc="$(git -C "$repo" rev-parse --short HEAD) (working tree, modified)"
  fi
fi
start=$(date +%s)
log "building hvsph $hvsph_desc (release preset) in $hvsph_build"
(cd "$hvsph_src" && cmake --preset release -B "$hvsph_build" -DCMAKE_CXX_COMPILER="$CXX") \
  >"$work/configure-hvsph.log" 2>&1 || { tail -30 "$work/configure-hvsph.log" >&2; exit 1; }
cmake --build "$hvsph_build" -j "$JOBS" --target sedov_side_by_side >"$work/build-hvsph.log" 2>&1 ||
  { tail -30 "$work/build-hvsph.log" >&2; exit 1; }
log "built hvsph in $(($(date +%s) - start)) s"
hvsph_bin=$hvsph_build/bench/sedov_side_by_side

flags_of() {  # the compile flags a build used for a target's sources
  sed -n 's/^CXX_FLAGS = //p' "$1" | head -1
}
portable_flags=$(flags_of "$work/build-sphexa-portable/main/src/sphexa/CMakeFiles/sphexa.dir/flags.make")
native_flags=$(flags_of "$work/build-sphexa-native/main/src/sphexa/CMakeFiles/sphexa.dir/flags.make")
hvsph_flags=$(flags_of "$hvsph_build/bench/CMakeFiles/sedov_side_by_side.dir/flags.make")

# --- runs --------------------------------------------------------------------------------
results=$work/results.tsv

value() {  # key line: the value of key=... in a line of key=value pairs
  tr ' ' '\n' <<<"$2" | sed -n "s/^$1=//p" | head -1
}
load_now() { cut -d' ' -f1 </proc/loadavg; }
record() {  # round code build scheme load line
  local line=$6
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" "$5" \
    "$(value particles "$line")" "$(value steps "$line")" "$(value seconds "$line")" \
    "$(value particle_steps_per_s "$line")" "$(value neighbours "$line")" "$(value time "$line")" \
    "$(value exact_radius "$line")" "$(value peak_radius "$line")" \
    "$(value peak_radius_error "$line")" "$(value halfway_radius "$line")" \
    "$(value halfway_radius_error "$line")" "$(value peak_density_ratio "$line")" \
    "$(value kinetic_share "$line")" >>"$results"
}

run_hvsph() {  # round interaction:integrator
  local interaction=${2%%:*} integrator=${2##*:} load line
  load=$(load_now)
  log "round $1: hvsph $interaction $integrator (load $load)"
  line=$(OMP_NUM_THREADS=1 "$hvsph_bin" run --interaction "$interaction" --integrator "$integrator" \
    --end-time "$END_TIME")
  echo "$line" >>"$work/hvsph-runs.log"
  line="$line neighbours=$(value neighbours_end "$line")"
  record "$1" hvsph release "$interaction $integrator" "$load" "$line"
}

run_sphexa() {  # round variant
  local variant=$2 dir=$work/run-$2-$1 load out k t steps seconds neighbours measured n
  rm -rf "$dir"
  mkdir -p "$dir"
  load=$(load_now)
  log "round $1: $variant --prop $SPHEXA_PROP (load $load)"
  (cd "$dir" && OMP_NUM_THREADS=1 "$work/build-$variant/main/src/sphexa/sphexa" --init sedov -n 50 \
    --prop "$SPHEXA_PROP" -s "$END_TIME" -w "$END_TIME" --ascii -f x,y,z,vx,vy,vz,rho,u,m \
    -o "$dir/dump" >"$dir/log.txt" 2>&1) || { tail -20 "$dir/log.txt" >&2; exit 1; }
  out=$(ls "$dir"/dump.*.txt | head -1)
  k=${out##*/dump.}
  k=${k%.txt}
  # In iteration k's block: "Total time: t" (the time of the state it evaluated and dumped),
  # then "=== Total time for iteration(k) s"; iterations 1 .. k-1 led to that state.
  read -r t steps seconds neighbours < <(awk -v k="$k" '
    /### Check ### Total time:/ { split($0, a, "Total time: "); split(a[2], b, ","); t = b[1] }
    /Avg neighbor count per particle:/ { split($0, a, "per particle: "); nb = a[2] }
    /=== Total time for iteration\(/ {
      match($0, /iteration\([0-9]+\)/); it = substr($0, RSTART + 10, RLENGTH - 11) + 0
      s = $NF; sub(/s$/, "", s)
      if (it < k) { sum += s; steps += 1; last_nb = nb }
      if (it == k) { t_dump = t }
    }
    END { printf "%s %d %.6f %s\n", t_dump, steps, sum, last_nb }' "$dir/log.txt")
  measured=$("$hvsph_bin" measure "$out" --time "$t")
  n=$(value particles "$measured")
  rm -f "$out"
  record "$1" sphexa "${variant#sphexa-}" "$SPHEXA_PROP" "$load" \
    "$measured steps=$steps seconds=$seconds neighbours=$neighbours particle_steps_per_s=$(
      awk -v n="$n" -v s="$steps" -v w="$seconds" 'BEGIN { printf "%.6g", n * s / w }')"
}

load_start="(not run: REPORT_ONLY=1)"
if [[ "${REPORT_ONLY:-0}" != 1 ]]; then
  load_start=$(uptime)
  printf 'round\tcode\tbuild\tscheme\tload\tparticles\tsteps\tseconds\tparticle_steps_per_s_core\tneighbours\ttime\texact_radius\tpeak_radius\tpeak_radius_error\thalfway_radius\thalfway_radius_error\tpeak_density_ratio\tkinetic_share\n' >"$results"
  log "results in $results"
  for round in $(seq 1 "$REPEATS"); do
    for r in $HVSPH_RUNS; do run_hvsph "$round" "$r"; done
    run_sphexa "$round" sphexa-portable
    run_sphexa "$round" sphexa-native
  done
fi
load_end=$load_start
[[ "${REPORT_ONLY:-0}" == 1 ]] || load_end=$(uptime)

# --- report ------------------------------------------------------------------------------
python3 - "$results" "$peer_commit" "$hvsph_desc" \
  "$portable_flags" "$native_flags" "$hvsph_flags" "$END_TIME" "$("$CXX" --version | head -1)" \
  "$load_start" "$load_end" <<'EOF'
import csv, statistics, sys
path, peer, ours, portable_flags, native_flags, hvsph_flags, end_time, compiler, load_start, load_end = sys.argv[1:11]
rows = list(csv.DictReader(open(path), delimiter="\t"))
print(f"SPH-EXA {peer}, hvsph {ours}, {compiler}; one OpenMP thread; end time {end_time}")
print(f"flags: hvsph '{hvsph_flags}'; sphexa-portable '{portable_flags}'; sphexa-native '{native_flags}'")
print(f"uptime before the runs: {load_start.strip()}")
print(f"uptime after the runs:  {load_end.strip()}")
print()
print("| round | code | build | scheme | load | steps | s | particle·steps/s/core | neighbours | t | peak r (vs R) | half-way R (vs R) | peak ρ/4 | kinetic share |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
pct = lambda x: f"{100 * float(x):+.1f} %"
for r in rows:
    print(f"| {r['round']} | {r['code']} | {r['build']} | {r['scheme']} | {r['load']} | {r['steps']} | "
          f"{float(r['seconds']):.1f} | {float(r['particle_steps_per_s_core']):.3g} | {float(r['neighbours']):.1f} | "
          f"{float(r['time']):.5f} | {float(r['peak_radius']):.4f} ({pct(r['peak_radius_error'])}) | "
          f"{float(r['halfway_radius']):.4f} ({pct(r['halfway_radius_error'])}) | "
          f"{float(r['peak_density_ratio']):.3f} | {float(r['kinetic_share']):.3f} |")
groups = {}
for r in rows:
    groups.setdefault((r["code"], r["build"], r["scheme"]), []).append(r)
print()
print("Medians over the rounds:")
print()
print("| code | build | scheme | particle·steps/s/core | s to t | steps | peak r error | half-way R error | peak ρ/4 |")
print("|---|---|---|---|---|---|---|---|---|")
med = {}
for key, rs in groups.items():
    m = {f: statistics.median(float(r[f]) for r in rs) for f in
         ("particle_steps_per_s_core", "seconds", "steps", "peak_radius_error", "halfway_radius_error", "peak_density_ratio")}
    med[key] = m
    print(f"| {key[0]} | {key[1]} | {key[2]} | {m['particle_steps_per_s_core']:.3g} | {m['seconds']:.1f} | "
          f"{m['steps']:.0f} | {pct(m['peak_radius_error'])} | {pct(m['halfway_radius_error'])} | {m['peak_density_ratio']:.3f} |")
print()
print("Ratios hvsph / SPH-EXA (medians; > 1: hvsph faster): particle·steps/s/core, and time to t (< 1: hvsph sooner)")
print()
print("| hvsph | against | particle·steps/s/core ratio | time-to-t ratio | peak r error (size), hvsph vs SPH-EXA | half-way R error (size), hvsph vs SPH-EXA | peak ρ/4, hvsph vs SPH-EXA |")
print("|---|---|---|---|---|---|---|")
for key, m in med.items():
    if key[0] != "hvsph":
        continue
    for other, o in med.items():
        if other[0] != "sphexa":
            continue
        print(f"| {key[2]} | sphexa-{other[1]} {other[2]} | "
              f"{m['particle_steps_per_s_core'] / o['particle_steps_per_s_core']:.2f} | "
              f"{m['seconds'] / o['seconds']:.2f} | "
              f"{100 * abs(m['peak_radius_error']):.1f} % vs {100 * abs(o['peak_radius_error']):.1f} % | "
              f"{100 * abs(m['halfway_radius_error']):.1f} % vs {100 * abs(o['halfway_radius_error']):.1f} % | "
              f"{m['peak_density_ratio']:.3f} vs {o['peak_density_ratio']:.3f} |")
EOF
log "done: $results"
