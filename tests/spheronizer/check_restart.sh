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
python3 "$(dirname "$0")/same_results.py" "$out/whole" "$out/parts" "continued and uninterrupted"
cat "$out/parts/run_info.json"
# the same with a plate ramp, stopped inside the ramp
R="$S --set time.ramp_s=0.03"
"$tool" run $R --out "$out/ramp-whole" 2> "$out/ramp-whole.log"
"$tool" run $R --set run.stop_after_s=0.07 --out "$out/ramp-parts" 2> "$out/ramp1.log"
grep -q "stopped at" "$out/ramp1.log"
DEM_ISA=sse2 "$tool" run $R --set threads=1 --restart "$out/ramp-parts/restart.bin" --out "$out/ramp-parts" 2> "$out/ramp2.log"
python3 "$(dirname "$0")/same_results.py" "$out/ramp-whole" "$out/ramp-parts" "ramped, continued from inside its ramp, and uninterrupted"
echo "ramped run continued from inside its ramp equals the uninterrupted one"
