#!/usr/bin/env bash
# A real `spheronizer run` killed with SIGKILL in the middle of its averaging phase (no chance to
# write anything more) and resumed with --restart from its last restart file gives the same bits
# as an uninterrupted run: fields.csv byte for byte, summary.json equal in every key but the wall time.
set -euo pipefail
tool=$1; out=$2
rm -rf "$out"; mkdir -p "$out"
S="--set LOAD=40 --set time.settle_s=0.05 --set time.spinup_min_s=0.05 --set time.spinup_max_s=0.1 --set average_s=0.5 --set run.restart_every_s=0.01 --set analysis.vtu_interval_s=0.05"
"$tool" run $S --out "$out/whole" 2> "$out/whole.log"
"$tool" run $S --out "$out/killed" 2> "$out/killed.log" &
pid=$!
for _ in $(seq 1 600); do  # until the averaging phase has begun (at most 60 s)
  grep -q -E "steady state|no plateau" "$out/killed.log" && break
  sleep 0.1
done
grep -q -E "steady state|no plateau" "$out/killed.log" || { kill -9 $pid; echo "FAILED: never reached the averaging phase" >&2; exit 1; }
sleep 0.3  # a few restart files into the averaging (one every 0.01 s simulated), long before its end
kill -9 $pid
rc=0; wait $pid || rc=$?
[ "$rc" -eq 137 ] || { echo "FAILED: the run was not killed mid-run (rc $rc): it finished first; lengthen average_s" >&2; exit 1; }
[ ! -f "$out/killed/summary.json" ] || { echo "FAILED: a summary exists after the kill" >&2; exit 1; }
[ -f "$out/killed/restart.bin" ]
ls "$out/killed" | grep -q 'tmp' && echo "note: a temporary file was left by the kill: $(ls "$out/killed" | grep tmp)"
echo "killed with SIGKILL 0.3 s (wall) after the averaging began"
"$tool" run $S --restart "$out/killed/restart.bin" --out "$out/killed" 2> "$out/resumed.log"
cmp "$out/whole/particles.pvd" "$out/killed/particles.pvd"
python3 "$(dirname "$0")/same_results.py" "$out/whole" "$out/killed" "resumed after SIGKILL and uninterrupted"
