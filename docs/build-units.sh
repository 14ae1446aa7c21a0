#!/usr/bin/env bash
# The whole release preset from a fresh build folder with `-j2` (docs/performance.md, "Build
# times"): the wall and CPU time, and each part's compile time, every translation unit timed by
# a compiler launcher (a wrapper that logs its compiler's start and end). Prints the figures.
# Run from the repository root: bash docs/build-units.sh [--units]   (about 9 minutes on 2 cores;
# --units lists every unit's time too)
set -euo pipefail
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cat > "$out/launch" <<'LAUNCH'
#!/usr/bin/env bash
start=$(date +%s.%N)
"$@" && rc=0 || rc=$?
source=""
for a in "$@"; do case "$a" in *.cpp | *.cxx) source="$a" ;; esac; done
echo "$start $(date +%s.%N) $source" >> "$HVSPH_UNIT_LOG"
exit $rc
LAUNCH
chmod +x "$out/launch"
export HVSPH_UNIT_LOG="$out/units.log"
cmake --preset release -B "$out/build" -DCMAKE_CXX_COMPILER_LAUNCHER="$out/launch" > /dev/null
/usr/bin/time -f "%e %U %S" -o "$out/time" cmake --build "$out/build" -j2 > /dev/null
read -r wall user sys < "$out/time"
python3 - "$out/units.log" "$wall" "$user" "$sys" "$PWD" "$@" <<'PY'
import sys
log, wall, user, system, root = sys.argv[1], *map(float, sys.argv[2:5]), sys.argv[5]
units = []  # (seconds, name): a source relative to the root, or tests/<executable>/unity_<k>_cxx.cxx
for line in open(log):
    fields = line.split()
    if len(fields) != 3:  # (a compiler call without a source)
        continue
    start, end, source = fields
    if "/Unity/" in source:  # a unity unit of the tests, in the build folder
        executable, unit = source.split("/CMakeFiles/")[1].split(".dir/Unity/")
        source = f"tests/{executable}/{unit}"
    units.append((float(end) - float(start), source.removeprefix(root + "/")))
parts = {}
for seconds, name in units:
    top, _, rest = name.partition("/")
    sub = rest.split("/")[0] if "/" in rest else ""
    if top == "tests":
        part = "tests"
    elif name == "examples/debris_cloud.cpp":
        part = name
    else:
        part = top + "/" + sub if sub else top
    total, count = parts.get(part, (0.0, 0))
    parts[part] = (total + seconds, count + 1)
print(f"{len(units)} translation units, {wall:.0f} s wall, {user + system:.0f} CPU-s (user + sys)")
for part, (seconds, count) in sorted(parts.items(), key=lambda kv: -kv[1][0]):
    print(f"  {part}: {count} units, {seconds:.0f} s")
if "--units" in sys.argv[6:]:  # every unit, the slowest first
    for seconds, name in sorted(units, reverse=True):
        print(f"    {seconds:6.1f} s  {name}")
PY
