#!/usr/bin/env bash
# The restart file does not grow with the averaging window: a tiny case (597 pellets) averaged over
# 0.02 s and over 0.04 s (restart every 0.01 s, so the last one is written at the end of the
# window) leaves restart.bin of the same size, although the longer run counts more collisions.
# The world's state (written after the statistics, from its magic DEMSTATn) holds the contacts
# alive at that instant, which differ between the two moments: the part before it (run state,
# block, field and collision statistics) must have the same size in both files, and the whole
# files differ by no more than the world states do.
set -euo pipefail
tool=$1; out=$2
rm -rf "$out"; mkdir -p "$out"
S="--set LOAD=30 --set time.settle_s=0.02 --set time.spinup_min_s=0.02 --set time.spinup_max_s=0.02 --set analysis.vtu_interval_s=0 --set run.restart_every_s=0.01"
for avg in 0.02 0.04; do
  "$tool" run $S --set average_s=$avg --out "$out/avg-$avg" 2> "$out/avg-$avg.log" || { cat "$out/avg-$avg.log"; exit 1; }
done
python3 - "$out" <<'PY'
import json, os, re, sys
out = sys.argv[1]
runs = {}
for avg in ("0.02", "0.04"):
    d = f"{out}/avg-{avg}"
    s = json.load(open(f"{d}/summary.json"))
    data = open(f"{d}/restart.bin", "rb").read()
    magic = [m.start() for m in re.finditer(rb"DEMSTAT[0-9]", data)]  # World::write_state, any version
    assert len(magic) == 1, f"{d}/restart.bin: the world state's magic DEMSTATn found {len(magic)} times, not once"
    world = magic[0]
    runs[avg] = (sum(s["collisions"].values()), s["averaging_time_s"], len(data), world)
    print(f"average_s = {avg}: averaged {s['averaging_time_s']:.4f} s, {runs[avg][0]} collisions "
          f"({s['collisions']}), restart.bin {len(data)} bytes: {world} before the world state, "
          f"{len(data) - world} the world state")
(n1, t1, b1, p1), (n2, t2, b2, p2) = runs["0.02"], runs["0.04"]
assert t2 > 1.5 * t1, f"the second window is not longer: {t1} s, {t2} s"
assert n2 > n1 > 0, f"the longer window did not count more collisions: {n1}, {n2}"
assert p1 == p2, f"the statistics in restart.bin grew with the window: {p1} -> {p2} bytes"
print(f"restart.bin: {b1} and {b2} bytes; before the world state {p1} bytes in both; the world states "
      f"differ by {(b2 - p2) - (b1 - p1):+d} bytes (the contacts alive at the instant); "
      f"{n2 - n1} more collisions in the longer window")
PY
