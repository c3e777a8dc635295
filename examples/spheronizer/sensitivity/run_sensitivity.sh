#!/bin/bash
# The sensitivity study of issue 17: what the seed leaves unknown, each at two values around
# today's, against REF (the embedded default, 0.5 s of averaging as the sweep's cases). Beside them
# three REF packings (seeds 1-3, each filled, settled and spun up on its own) for the run-to-run
# scatter. Geometry and density change the filling, so those cases are filled anew (seed 1, their
# reference packing 1); the damping and the wall's stiffness branch from packing 1's spun-up state
# (reference: the baseline branch, REF continued the same way). A finished run (its summary.json) is
# kept, so a stopped study continues where it stopped.
# usage: run_sensitivity.sh SPHERONIZER OUT_DIR [THREADS] [--set KEY=VALUE ...]   (then sensitivity.py OUT_DIR)
set -euo pipefail
tool=$1
out=$2
threads=${3:-2}
case "$threads" in *[!0-9]* | "") echo "THREADS must be a number (give it before any --set)" >&2; exit 2 ;; esac
shift 2
[ $# -gt 0 ] && shift
extra=("$@")  # e.g. a quick check: --set LOAD=20 --set time.settle_s=0.02 ...
branch_spinup=${BRANCH_SPINUP_S:-0.4}
mkdir -p "$out"
common=(--no-figures --set run.threads="$threads" --set average_s=0.5 --set analysis.vtu_interval_s=0
  --set run.restart_every_s=0)
full() {  # name, --set ...: filled, settled and spun up from rest
  local name=$1
  shift
  [ -f "$out/$name/summary.json" ] && return 0
  echo "== $name (from scratch) $(date -u +%H:%M:%S)" >&2
  "$tool" run "${common[@]}" --out "$out/$name" "$@" "${extra[@]}" 2> "$out/$name.log" || { tail -5 "$out/$name.log"; exit 1; }
}
branch() {  # name, --set ...: from packing 1's spun-up state
  local name=$1
  shift
  [ -f "$out/$name/summary.json" ] && return 0
  echo "== $name (branch) $(date -u +%H:%M:%S)" >&2
  "$tool" run "${common[@]}" --out "$out/$name" --set run.initial_state="$out/packing1/spun_up_state.dump" \
    --set run.initial_state_check=warn --set run.initial_state_max_overlap=1 --set time.settle_s=0 \
    --set time.spinup_min_s="$branch_spinup" "$@" "${extra[@]}" 2> "$out/$name.log" || { tail -5 "$out/$name.log"; exit 1; }
}
full packing1 --set run.seed=1
branch baseline
branch damping_low --set material.damping=0.05
branch damping_high --set material.damping=0.2
branch wall_stiffness_half --set process.ST_wall=0.4
branch wall_stiffness_double --set process.ST_wall=1.6
full packing2 --set run.seed=2
full packing3 --set run.seed=3
full stud_small --set run.seed=1 --set geometry.stud=2.0
full stud_large --set run.seed=1 --set geometry.stud=4.0
full groove_narrow --set run.seed=1 --set geometry.groove=1.5
full groove_wide --set run.seed=1 --set geometry.groove=3.0
full groove_shallow --set run.seed=1 --set geometry.groove_depth=1.0
full groove_deep --set run.seed=1 --set geometry.groove_depth=2.0
full density_low --set run.seed=1 --set material.density=1200
full density_high --set run.seed=1 --set material.density=1800
echo "all runs in $out" >&2
