#!/usr/bin/env bash
# A run stopped mid-averaging (and a ramped one stopped inside its ramp) (AVX-512 or the CPU's best path, 2 threads) and continued from its
# restart with SSE2 on 1 thread gives the same summary.json (apart from wall_time_s) and the same
# fields.csv as the uninterrupted run.
set -euo pipefail
tool=$1; out=$2
rm -rf "$out"; mkdir -p "$out"
S="--set LOAD=40 --set time.settle_s=0.05 --set time.spinup_min_s=0.05 --set time.spinup_max_s=0.1 --set average_s=0.1 --set run.restart_every_s=0.02 --set analysis.vtu_interval_s=0.02"
"$tool" run $S --out "$out/whole" 2> "$out/whole.log"
"$tool" run $S --set run.stop_after_s=0.26 --out "$out/parts" 2> "$out/part1.log"
grep -q "stopped at" "$out/part1.log"
[ ! -f "$out/parts/summary.json" ]
DEM_ISA=sse2 "$tool" run $S --set threads=1 --restart "$out/parts/restart.bin" --out "$out/parts" 2> "$out/part2.log"
cmp "$out/whole/fields.csv" "$out/parts/fields.csv"
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
a, b = (json.load(open(f"{out}/{d}/summary.json")) for d in ("whole", "parts"))
for s in (a, b):
    s.pop("wall_time_s")
diff = [k for k in a if a[k] != b.get(k)]
assert not diff, f"summaries differ in {diff}"
print("continued run equals the uninterrupted one:", json.load(open(f"{out}/parts/run_info.json")))
PY
# the same with a plate ramp, stopped inside the ramp
R="$S --set time.ramp_s=0.03"
"$tool" run $R --out "$out/ramp-whole" 2> "$out/ramp-whole.log"
"$tool" run $R --set run.stop_after_s=0.07 --out "$out/ramp-parts" 2> "$out/ramp1.log"
grep -q "stopped at" "$out/ramp1.log"
DEM_ISA=sse2 "$tool" run $R --set threads=1 --restart "$out/ramp-parts/restart.bin" --out "$out/ramp-parts" 2> "$out/ramp2.log"
cmp "$out/ramp-whole/fields.csv" "$out/ramp-parts/fields.csv"
echo "ramped run continued from inside its ramp equals the uninterrupted one"
