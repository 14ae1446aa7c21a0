#!/usr/bin/env bash
# Neighbour lists that survive evaluations (docs/performance.md, "Neighbour lists that survive
# evaluations"; issue 21, item 2): bench/bench_skin_lists.cpp, CellList against SkinLists, three
# repetitions in random interleaving, then its tables. Run from the repository root after
#   cmake --preset release && cmake --build --preset release -j2 --target bench_skin_lists
#   bash docs/skin-lists.sh            # about 8 minutes on 2 cores; TABLE_ONLY=1: tables only
set -euo pipefail
json=${JSON:-docs/data/skin-lists/bench_skin_lists.json}
if [ -z "${TABLE_ONLY:-}" ]; then
  mkdir -p "$(dirname "$json")"
  build/release/bench/bench_skin_lists --benchmark_repetitions=3 \
    --benchmark_enable_random_interleaving=true --benchmark_min_time=0.5 \
    --benchmark_out="$json" --benchmark_out_format=json >/dev/null
fi
python3 - "$json" <<'EOF'
import json, sys
data = json.load(open(sys.argv[1]))
med = {}
for b in data["benchmarks"]:
    if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median":
        med[b["run_name"].replace("/manual_time", "").split("/iterations")[0]] = b
print(f"{data['context']['date']}, {data['context']['num_cpus']} cores, load average "
      f"{', '.join(f'{x:.2f}' for x in data['context'].get('load_avg', []))}; medians of 3\n")
print("| step | n | η | threads | CellList (k particle·steps/s) | SkinLists | SkinLists / CellList "
      "| fresh builds | bytes/particle kept, CellList / SkinLists | heap peak, bytes/particle |")
print("|---|---|---|---|---|---|---|---|---|---|")
for scheme in ("standard", "riemann", "standard-leapfrog", "standard-drift"):
    for eta in (120, 144):
        for threads in (1, 2):
            tail = f"n:100000/eta:{eta}/threads:{threads}"
            a = med.get(f"step/{scheme}/cells/{tail}")
            b = med.get(f"step/{scheme}/skin/{tail}")
            if not a or not b:
                continue
            ra, rb = a["items_per_second"] / 1e3, b["items_per_second"] / 1e3
            print(f"| {scheme} | {a['n']:.0f} | {eta / 100} | {threads} | {ra:.0f} | {rb:.0f} | "
                  f"{rb / ra:.2f} | {100 * b['fresh_share']:.0f} % | "
                  f"{a['bytes_per_particle']:.0f} / {b['bytes_per_particle']:.0f} | "
                  f"{a['peak_bytes_per_particle']:.0f} / {b['peak_bytes_per_particle']:.0f} |")
print("\n| 4-1289 impact | particles | steps | threads | CellList (s) | SkinLists (s) | speed-up "
      "| fresh builds | largest velocity difference / impact speed |")
print("|---|---|---|---|---|---|---|---|---|")
for key, b in med.items():
    if not key.startswith("impact/"):
        continue
    parts = dict(p.split(":") for p in key.split("/")[2:])
    what = f"{key.split('/')[1]}, {int(parts['spacing']) / 100} mm, {parts['until']} µs"
    print(f"| {what} | {b['particles']:.0f} | {b['steps']:.0f} | {parts['threads']} | "
          f"{b['cells_s']:.2f} | {b['skin_s']:.2f} | {b['speedup']:.2f} | "
          f"{100 * b['fresh_share']:.0f} % | {b['velocity_difference']:.1e} |")
EOF
