#!/usr/bin/env bash
# Our side of the LIGGGHTS comparison without LIGGGHTS: a settled-state dump (300 pellets on a
# lattice above the flat plate, in the deck's frame) through dem_peer_engine spin, window and flow,
# the flow frames through bench/peer_flow.py reduce and compare, the windows through peer_report.py.
# Every step's output goes to a log in the output folder; on a failure the failing line and the
# tail of every log are printed (ctest --output-on-failure shows them).
set -euo pipefail
engine=$1; root=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
show_logs() {
  local status=$? line=$1
  echo "check_peer_engine.sh: failed (exit $status) at line $line; logs in $out:"
  for f in "$out"/*.log "$out"/report.txt; do
    [ -f "$f" ] && { echo "---- $f"; tail -n 40 "$f"; }
  done
  return 0
}
trap 'show_logs $LINENO' ERR
python3 - "$out/settled.dump" <<'PY'
import sys
pts = [(i * 0.0045 - 0.03, j * 0.0045 - 0.03, 0.003 + k * 0.0045) for i in range(10) for j in range(10) for k in range(3)]
with open(sys.argv[1], "w") as f:
    f.write("ITEM: TIMESTEP\n10775\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff ff\n-0.16 0.16\n-0.16 0.16\n-0.005 0.25\n" % len(pts))
    f.write("ITEM: ATOMS id x y z vx vy vz omegax omegay omegaz radius \n")
    for n, (x, y, z) in enumerate(pts):
        f.write("%d %g %g %g 0 0 0 0 0 0 0.002 \n" % (n + 1, x, y, z))
PY
"$engine" spin --dump "$out/settled.dump" --plate flat --threads 1 --spin-s 0.02 --out "$out/state.bin" 2> "$out/spin.log"
"$engine" window --state "$out/state.bin" --plate flat --threads 2 --steps 100 > "$out/window.json" 2> "$out/window.log"
python3 - "$out/window.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["particles"] == 300 and r["steps"] == 100 and r["particle_steps_per_s"] > 0, r
PY
python3 -c "
import json
w = json.load(open('$out/window.json')); w['load_g'] = 600
l = dict(w, engine='liggghts', particle_steps_per_s=w['particle_steps_per_s'] / 10)
open('$out/windows.jsonl', 'w').write(json.dumps(w) + '\n' + json.dumps(l) + '\n')"
python3 "$root/bench/peer_report.py" "$out/windows.jsonl" "$out/results" > "$out/report.txt" 2> "$out/report.log"
grep -q "flat *600 *2 .* 10.00" "$out/report.txt"
for k in 1 2; do
  "$engine" flow --dump "$out/settled.dump" --plate flat --threads 1 --jitter-seed $k --spin-s 0.01 --average-s 0.02 \
    --frame-s 0.01 --out "$out/ours_$k.dump" 2> "$out/flow_$k.log"
  [ "$(grep -c TIMESTEP "$out/ours_$k.dump")" = 3 ]
  /usr/bin/python3 "$root/bench/peer_flow.py" reduce "$out/ours_$k.dump" flat "$out/ours_$k.json" > "$out/reduce_$k.log" 2>&1
done
/usr/bin/python3 "$root/bench/peer_flow.py" compare "$out/cmp.json" "$out/ours_1.json" "$out/ours_2.json" > "$out/compare.log" 2>&1
python3 -c "
import json; c = json.load(open('$out/cmp.json'))
assert c['statistics']['v_toroidal']['ours']['copies'] == 2
assert c['occupancy_correlation']['within_ours'] > 0.9, c['occupancy_correlation']"
echo "peer engine checked"
