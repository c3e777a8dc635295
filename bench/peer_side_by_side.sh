#!/usr/bin/env bash
# Our engine and LIGGGHTS 3.8 side by side on the same machine, case, law, time step, lid and state:
#   bash bench/peer_side_by_side.sh [--all | --loads "G ..."] [--windows N] [--steps N] [--prepare-only]
# Default 600 g, cross-hatched and flat plates; --all adds 300, 900 and 1200 g; --loads names them. Both engines use
# LIGGGHTS' linear spring-dashpot (`model hooke tangential history`, e = 0.25, the peer deck's
# Young's moduli: K1 = 800 N/m), dt = 1.8561093e-5 s, skin 2 mm, the deck's lid. LIGGGHTS fills and
# settles (0.2 s); its settled state (a dump) is where both start: the plate at 1000 rpm from
# angle 0 for 0.5 s, each engine its own spin-up. Then windows of N steps (default 3000), the two
# engines interleaved, W of each (default 3), at 1 core (LIGGGHTS 1 rank, ours 1 thread) and at 2
# (mpirun -np 2, 2 threads); medians reported. LIGGGHTS' plates are its best: the moving mesh for
# the cross-hatched plate, the static mesh with a rotating surface velocity for the flat one; ours
# the analytic cross-hatched plate and the flat disk, and (rows hatched-stl) the cross-hatched plate
# as LIGGGHTS' own triangles against the same LIGGGHTS windows. Settled and spun-up states are cached in
# build/peer-cache/ (a rerun skips them; --prepare-only makes them and stops, so the slow spin-ups can
# run while the machine is busy and the timed windows later on a quiet one). Writes
# bench/results/peer-<date>.json and prints a table.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
cache=$build/peer-cache
deck_src=${DEM_PEER_DECK:-$root/../shared/peers/liggghts}
loads=(600); windows=3; steps=3000; prepare_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --all) loads=(300 600 900 1200) ;;
    --loads) read -r -a loads <<< "$2"; shift ;;
    --windows) windows=$2; shift ;;
    --steps) steps=$2; shift ;;
    --prepare-only) prepare_only=1 ;;
    *) echo "usage: $0 [--all | --loads \"G ...\"] [--windows N] [--steps N] [--prepare-only]" >&2; exit 2 ;;
  esac
  shift
done
source "$root/bench/peer_common.sh"
mpi="mpirun --allow-run-as-root --oversubscribe"
lig() {  # ranks, input, log, vars...
  local np=$1 input=$2 log=$3; shift 3
  if [ "$np" = 1 ]; then liggghts "$@" -in "$input" -log "$log" -echo none > "$log.screen" 2>&1
  else $mpi -np "$np" liggghts "$@" -in "$input" -log "$log" -echo none > "$log.screen" 2>&1; fi
}
results=$cache/windows-$(date -u +%Y%m%dT%H%M%SZ).jsonl
: > "$results"
for load in "${loads[@]}"; do
  npart=$(python3 -c "print(round($load / 1000 / (1500 * 4 / 3 * 3.141592653589793 * 0.002**3)))")
  for plate in hatched flat; do
    tag=${plate}${load}_hooke
    if [ ! -f "restart/${tag}_settled.restart" ]; then
      echo "LIGGGHTS: filling and settling $tag ($npart particles)" >&2
      lig 1 in.settle_dump "logs/settle_$tag.log" -var plate $plate -var npart $npart -var tag $tag $law
    fi
    if [ ! -f "restart/${tag}_spun.restart" ]; then
      echo "LIGGGHTS: spinning up $tag (0.5 s, 2 ranks)" >&2
      lig 2 in.spin "logs/spin_$tag.log" -var plate $plate -var tag $tag -var tspin 0.5 $law
    fi
    if [ ! -f "$cache/ours_$tag.state" ]; then
      echo "ours: spinning up $tag (0.5 s, 2 threads) from the LIGGGHTS settled state" >&2
      "$engine" spin --dump "restart/${tag}_settled.dump" --plate $plate --threads 2 --spin-s 0.5 \
        --out "$cache/ours_$tag.state" 2> "logs/ours_spin_$tag.log"
    fi
    # the cross-hatched plate also as LIGGGHTS' own triangles on our side (rows hatched-stl)
    if [ $plate = hatched ] && [ ! -f "$cache/ours_stl_$tag.state" ]; then
      echo "ours: spinning up $tag on the plate's triangles (0.5 s, 2 threads)" >&2
      "$engine" spin --dump "restart/${tag}_settled.dump" --plate stl --threads 2 --spin-s 0.5 \
        --out "$cache/ours_stl_$tag.state" 2> "logs/ours_stl_spin_$tag.log"
    fi
    [ $prepare_only = 1 ] && continue
    extra=""; [ $plate = flat ] && extra="-var surfvel 1 -var rot 0"
    for threads in 1 2; do
      for w in $(seq 1 "$windows"); do
        log=logs/window_${tag}_np${threads}_$w.log
        lig $threads in.window "$log" -var plate $plate -var tag $tag -var nmeas "$steps" $law $extra
        python3 - "$log" "$plate" "$load" "$threads" >> "$results" <<'PY'
import json, re, sys
log, plate, load, threads = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
text = open(log).read()
m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
lines = text.splitlines()
head = [i for i, l in enumerate(lines) if l.split()[:1] == ["Step"]][-1]
names = lines[head].split()
rows = [l.split() for l in lines[head + 1:] if l.split() and l.split()[0].isdigit()]
cn = float(rows[-1][names.index("cnm" if "cnm" in names else "c_cnm")])
wall, n_steps, atoms = float(m.group(1)), int(m.group(3)), int(m.group(4))
print(json.dumps({"engine": "liggghts", "plate": plate, "load_g": load, "threads": threads, "particles": atoms,
                  "steps": n_steps, "wall_s": wall, "particle_steps_per_s": atoms * n_steps / wall,
                  "pair_contacts_per_particle": cn, "sim_s_per_wall_s": n_steps * 1.8561093e-5 / wall}))
PY
        "$engine" window --state "$cache/ours_$tag.state" --plate $plate --threads $threads --steps "$steps" \
          | python3 -c "import json,sys; r=json.loads(sys.stdin.read()); r['load_g']=$load; print(json.dumps(r))" >> "$results"
        shown=2
        if [ $plate = hatched ]; then
          "$engine" window --state "$cache/ours_stl_$tag.state" --plate stl --threads $threads --steps "$steps" \
            | python3 -c "import json,sys; r=json.loads(sys.stdin.read()); r['load_g']=$load; print(json.dumps(r))" >> "$results"
          shown=3
        fi
        tail -$shown "$results" | python3 -c "
import json,sys
for l in sys.stdin: r=json.loads(l); print('  %-8s %-7s %4d g %d core(s): %.3g particle-steps/s' % (r['engine'], r['plate'], r['load_g'], r['threads'], r['particle_steps_per_s']), file=sys.stderr)"
      done
    done
  done
done
if [ $prepare_only = 1 ]; then
  rm -f "$results"
  echo "prepared: settled and spun-up states of ${loads[*]} g in $cache" >&2
  exit 0
fi
python3 "$root/bench/peer_report.py" "$results" "$root/bench/results"
