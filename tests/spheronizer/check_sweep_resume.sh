#!/usr/bin/env bash
# A sweep (three tiny cases) writes Tables 3-4 and the directions; rerun after a "kill" (one case's
# summary removed, its restart kept) it keeps the finished cases, continues the other, and gives
# the same tables.
set -euo pipefail
tool=$1; out=$2
rm -rf "$out"
S="--set LOAD=20 --set time.settle_s=0.03 --set time.spinup_min_s=0.03 --set time.spinup_max_s=0.05 --set average_s=0.03 --set analysis.vtu_interval_s=0"
"$tool" sweep $S --only REF,ROT+,CoR- --out "$out" 2> "$out.log1"
for f in table3.csv table4.csv directions.csv; do [ -s "$out/$f" ]; cp "$out/$f" "$out.$f"; done
grep -q "^v_toroidal,ROT+,up," "$out/directions.csv"
rm "$out/ROT+/summary.json"
"$tool" sweep $S --only REF,ROT+,CoR- --out "$out" 2> "$out.log2"
grep -q "REF is finished, kept" "$out.log2"
grep -q "CoR- is finished, kept" "$out.log2"
grep -q "running ROT+" "$out.log2"
for f in table3.csv table4.csv directions.csv; do cmp "$out/$f" "$out.$f"; done
msg=$("$tool" sweep $S --only NOPE --out "$out" 2>&1 || true)
grep -q "'NOPE' is not a case" <<<"$msg"
echo "sweep resumed with identical tables"
