#!/usr/bin/env bash
# The concealed-effect proof of `spheronizer diagnose` (issue 18): make the recordings (ours, and
# LIGGGHTS' with --liggghts), fix the z threshold on the development split, judge the tool on the
# evaluation split with it. Finished diagnoses are kept: rerun to continue a stopped set.
#   bash examples/diagnosis/run_set.sh [--size reduced|full] [--liggghts] [--out DIR]
# reduced: 100 g at 1500 rpm, 60 frames from 0.6 s (each diagnosis ~4-11 min on 2 cores);
# full: 600 g at 1000 rpm, Walton-Braun, 100 frames from 1 s (each ~20-30 min; 25 cases ~10 h).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
size=reduced; liggghts=0; out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size=$2; shift ;;
    --liggghts) liggghts=1 ;;
    --out) out=$2; shift ;;
    *) echo "usage: $0 [--size reduced|full] [--liggghts] [--out DIR]" >&2; exit 2 ;;
  esac
  shift
done
case "$size" in reduced | full) ;; *) echo "--size must be reduced or full" >&2; exit 2 ;; esac
[ -n "$out" ] || out=$root/out/concealed_$size
tool=$root/build/tools/spheronizer
[ -x "$tool" ] || { echo "build first: cmake -S . -B build && cmake --build build -j2" >&2; exit 1; }
set_py=$root/tools/diagnose/concealed_set.py
python3 "$set_py" make "$tool" "$out" --size "$size"
python3 "$set_py" evaluate "$tool" "$out" --split dev
python3 "$set_py" thresholds "$out" --split dev
z=$(sed -n 's/^chosen z threshold: \([0-9.]*\).*/\1/p' "$out/thresholds_dev.md")
[ -n "$z" ] || { echo "no z threshold from the development split (no control diagnosed?)" >&2; exit 1; }
python3 "$set_py" evaluate "$tool" "$out" --split eval --z-threshold "$z"
if [ "$liggghts" = 1 ]; then
  [ "$size" = reduced ] || { echo "--liggghts: the LIGGGHTS set is made at the reduced size" >&2; exit 2; }
  python3 "$set_py" make-liggghts "$tool" "${out}_liggghts"
  python3 "$set_py" evaluate "$tool" "${out}_liggghts" --split eval --z-threshold "$z"
fi
