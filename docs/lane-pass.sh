#!/usr/bin/env bash
# The pair pass across lanes (docs/performance.md, "The pair pass across lanes"; issue 21,
# item 3): bench/bench_lane_pass.cpp built by the release preset (portable: SSE2) and by the
# native preset (-march=native), each run with three repetitions in random interleaving, then the
# tables. Run from the repository root:
#   bash docs/lane-pass.sh      # about 15 minutes on 2 cores, builds included; TABLE_ONLY=1:
#                               # the tables of the JSON files already there
set -euo pipefail
dir=${DIR:-docs/data/lane-pass}
if [ -z "${TABLE_ONLY:-}" ]; then
  mkdir -p "$dir"
  for preset in release native; do
    cmake --preset "$preset" > /dev/null
    cmake --build --preset "$preset" -j2 --target bench_lane_pass > /dev/null
    "build/$preset/bench/bench_lane_pass" --benchmark_repetitions=3 \
      --benchmark_enable_random_interleaving=true --benchmark_min_time=0.3 \
      --benchmark_out="$dir/$preset.json" --benchmark_out_format=json > /dev/null
  done
fi
python3 - "$dir" <<'PY'
import json, sys
for preset in ("release", "native"):
    data = json.load(open(f"{sys.argv[1]}/{preset}.json"))
    med = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median":
            med[b["run_name"].replace("/manual_time", "")] = b
    print(f"\n{preset} preset: {data['context']['date']}, {data['context']['num_cpus']} cores, "
          f"load average {', '.join(f'{x:.2f}' for x in data['context'].get('load_avg', []))}; "
          "medians of 3\n")
    print("| scheme | n | η | threads | pair pass, single (M pairs/s) | lanes | lanes / single "
          "| SSP-RK2 step, single (k particle·steps/s) | lanes | lanes / single |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for scheme in ("standard", "riemann", "riemann-hybrid-nc"):
        for tail in ("n:100000/eta:120/threads:1", "n:100000/eta:120/threads:2",
                     "n:100000/eta:144/threads:1", "n:100000/eta:144/threads:2",
                     "n:1000000/eta:120/threads:1"):
            rows = [med.get(f"{kind}/{scheme}/{pass_}/{tail}")
                    for kind in ("pair_pass", "step") for pass_ in ("single", "lanes")]
            if not all(rows):
                continue
            ps, pl = (r["pairs_per_s_excl_build"] / 1e6 for r in rows[:2])
            ss, sl = (r["items_per_second"] / 1e3 for r in rows[2:])
            n, eta, threads = (p.split(":")[1] for p in tail.split("/"))
            print(f"| {scheme} | {n} | {int(eta) / 100} | {threads} | {ps:.1f} | {pl:.1f} | "
                  f"{pl / ps:.2f} | {ss:.0f} | {sl:.0f} | {sl / ss:.2f} |")
PY
