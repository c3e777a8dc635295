#!/usr/bin/env bash
# Issue 13's defects of the spheronizer tool, each as a user met it (every case with a time limit):
# a huge dt stops at once with the time-step error (it hung); unwritable results are an error naming
# the path (they were "done", rc 0); restarts refuse damage, another configuration (naming the
# keys) and a missing file (each misreported or accepted); a folder as --config is an error (it was
# an empty config); more threads than the machine has get a note.
set -euo pipefail
tool=$1; out=$2
rm -rf "$out"; mkdir -p "$out"
T="--set LOAD=20 --set time.settle_s=0.02 --set time.spinup_min_s=0.02 --set time.spinup_max_s=0.02 --set average_s=0.02 --set analysis.vtu_interval_s=0"
fail() { echo "FAILED: $*" >&2; exit 1; }
expect_error() {  # name, pattern, command...: the command fails within 60 s and says pattern
  local name=$1 pattern=$2; shift 2
  local rc=0
  timeout 60 "$@" > "$out/$name.log" 2>&1 || rc=$?
  [ "$rc" -ne 0 ] || fail "$name: exit code 0"
  [ "$rc" -ne 124 ] || fail "$name: still running after 60 s (hang)"
  grep -q -- "$pattern" "$out/$name.log" || { cat "$out/$name.log" >&2; fail "$name: no '$pattern' in the message"; }
  echo "ok: $name (rc $rc): $(grep -m1 -- "$pattern" "$out/$name.log" | cut -c1-160)"
}
# 1. a time step that rounds every phase to zero steps
expect_error dt_one "at least 3 are required" "$tool" run --set time.dt=1 --out "$out/dt"
expect_error dt_coarse "time step" "$tool" run --set time.dt=0.7 --out "$out/dt"
# 8. an explicit dt reports its steps per stiffest quarter-period (it printed 0.0): REF's unloading
# K2 = K1 / e^2 = 800 / 0.0625 = 12800 N/m, m_eff = m / 2 = 1500 * 4/3 pi (2 mm)^3 / 2 = 2.513e-5 kg,
# quarter-period pi/2 sqrt(m_eff / K2) = 6.960e-5 s: 13.9 steps of 5 us
"$tool" run $T --set time.dt=5e-6 --set run.stop_after_s=0.0001 --out "$out/dt5" 2> "$out/dt5.log"
grep -q "dt = 5e-06 s, 13.9 steps per stiffest quarter-period" "$out/dt5.log" || { cat "$out/dt5.log" >&2; fail "explicit dt: steps per quarter-period not reported"; }
echo "ok: an explicit dt of 5 us reports 13.9 steps per stiffest quarter-period"
# 2. results that cannot be written
mkdir -p "$out/unwritable/summary.json" "$out/unwritable/fields.csv"
touch "$out/unwritable/config.toml.tmp.999999999"  # a temporary left by a killed run (no such process)
expect_error unwritable "cannot replace '$out/unwritable/fields.csv'" "$tool" run $T --out "$out/unwritable"
grep -q "cannot replace '$out/unwritable/summary.json'" "$out/unwritable.log" || fail "unwritable: summary.json not named too"
[ -f "$out/unwritable/plate_profile.csv" ] && [ -f "$out/unwritable/run_info.json" ] || fail "unwritable: the writable outputs were not written"
[ ! -e "$out/unwritable/config.toml.tmp.999999999" ] || fail "a dead run's temporary was left"
echo "ok: every failed output named, the others written, a dead run's temporary removed"
# 3. restarts
"$tool" run $T --set run.restart_every_s=0.01 --set run.stop_after_s=0.03 --out "$out/r" 2> "$out/r.log"
grep -q "stopped at" "$out/r.log" || fail "the restart run did not stop"
size=$(stat -c %s "$out/r/restart.bin")
cp "$out/r/restart.bin" "$out/flipped.bin"
printf '%*s' 64 '' | tr ' ' '\377' | dd of="$out/flipped.bin" bs=1 seek=$((size / 2)) conv=notrunc status=none
expect_error flipped "damaged" "$tool" run $T --restart "$out/flipped.bin" --out "$out/r2"
expect_error other_load "process.LOAD: 20 (restart) vs 300 (now)" "$tool" run $T --set LOAD=300 --restart "$out/r/restart.bin" --out "$out/r2"
expect_error other_cor "process.CoR: 0.25 (restart) vs 0.5 (now)" "$tool" run $T --set CoR=0.5 --restart "$out/r/restart.bin" --out "$out/r2"
expect_error other_vessel "geometry.vessel_diameter: 300 (restart) vs 250 (now)" "$tool" run $T --set geometry.vessel_diameter=250 --restart "$out/r/restart.bin" --out "$out/r2"
expect_error missing "No such file" "$tool" run $T --restart "$out/none.bin" --out "$out/r2"
head -c 100 "$out/r/restart.bin" > "$out/short.bin"
expect_error truncated "truncated" "$tool" run $T --restart "$out/short.bin" --out "$out/r2"
# a free key (the averaging length, the threads) may change on continuation
"$tool" run $T --set average_s=0.03 --set threads=1 --restart "$out/r/restart.bin" --out "$out/r" 2> "$out/free.log" || { cat "$out/free.log" >&2; fail "a continuation with a longer average_s was refused"; }
echo "ok: a continuation with average_s and threads changed runs"
# 5. a folder as --config
expect_error config_folder "is a folder" "$tool" config --config "$out"
# 8. more threads than the machine has: a note, and the run goes on
"$tool" config --set threads=1000 > /dev/null 2> "$out/threads.log"
grep -q "note: run.threads = 1000 is more than the" "$out/threads.log" || fail "no note for threads=1000"
echo "ok: threads=1000 noted"
