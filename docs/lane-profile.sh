#!/usr/bin/env bash
# Where the pair pass across lanes spends its time (docs/performance.md, "The pair pass across
# lanes"): perf samples of `pair_loop/3d/standard` at 10^5, η = 1.2, one thread, in the native
# preset's bench_pair_loops (HVSPH_VECTOR_PAIRS on), the lane pass's share of the samples, and its
# samples summed by kind of instruction. Needs perf. From the repository root:
#   cmake --preset native && cmake --build --preset native -j2 --target bench_pair_loops
#   bash docs/lane-profile.sh        # about a minute
set -euo pipefail
data=$(mktemp)
trap 'rm -f "$data" "$data.report" "$data.annotate"' EXIT
perf record -q -o "$data" build/native/bench/bench_pair_loops \
  --benchmark_filter='pair_loop/3d/standard/n:100000/eta:120/threads:1/' \
  --benchmark_min_time=2 > /dev/null 2>&1
perf report -i "$data" --stdio > "$data.report" 2> /dev/null
grep -E '^ +[0-9.]+%' "$data.report" | sed -n 1,3p | cut -c1-110
symbol=$(grep -o 'hvsph::LanePairPass.*' "$data.report" | sed -n 1p | sed 's/ *$//')
perf annotate -i "$data" --stdio -s "$symbol" > "$data.annotate" 2> /dev/null
grep -E '^ +[0-9]+\.[0-9]+ :' "$data.annotate" | python3 -c '
import collections, re, sys
share = collections.Counter()
for line in sys.stdin:
    f = line.split()
    percent, op, args = float(f[0]), (f[3] if len(f) > 3 else ""), " ".join(f[4:])
    if re.match(r"v(mul|add|sub|div|sqrt|f[n]?m(add|sub)|max|min|cmp|and|or|xor|blend)\w*pd", op):
        kind = "packed arithmetic (the lanes)"
    elif re.match(r"v(add|mul|max|min|sub|u?comi)\w*sd", op):
        kind = "scalar arithmetic (the sums into i and j)"
    elif op.startswith(("vmovhpd", "vmovlpd", "vinsert", "vpinsr", "vunpck", "vperm", "vshuf",
                        "vbroadcast", "vpmovzx", "vmovq", "vpextr", "vextract", "vpshuf")):
        kind = "inserts and shuffles (the emulated gathers)"
    elif op.startswith(("vmov", "mov", "lea")):
        kind = "scalar loads, stores and moves"
    else:
        kind = "other"
    share[kind] += percent
for kind, percent in share.most_common():
    print(f"{percent:5.1f} % {kind}")
'
