#!/usr/bin/env bash
# Same flow, not only same size: both engines with LIGGGHTS' hooke law from the same settled
# state (LIGGGHTS' fill and 0.2 s settle at 600 g), each as COPIES copies perturbed by U(+-1e-9 m)
# per coordinate, SPIN s of spin-up, then AVERAGE s of frames every 0.01 s reduced by the same code
# (bench/peer_flow.py): mean toroidal and poloidal speed, mean height, height quantiles at the
# wall, particles seen in a wall sector, occupancy of the poloidal cut (correlation of the maps).
#   bash bench/peer_same_flow.sh [--plate flat|hatched] [--ours-plate hatched|stl|stl-liggghts|flat-stl] [--copies 3] [--spin 0.8]
#                                [--average 0.5] [--load 600] [--rpm 1000]
# --load G: G grams of the deck's pellets, LIGGGHTS' own fill and settle (cached per load); --rpm R: the
# plate's speed (results of loads and speeds other than 600 g, 1000 rpm carry them in their names).
# --ours-plate stl: our side on the deck's own cross-hatched mesh (the triangles LIGGGHTS moves)
# instead of the analytic plate (flat-stl: the flat plate's triangles, through the same feature-wall
# path as the cross-hatched plate), against the same LIGGGHTS copies: which of the differences the
# plate's representation makes; stl-liggghts: those triangles with LIGGGHTS 3.8's mesh contact (one
# contact per triangle, its edge and corner rules, geometry.mesh_contact = liggghts): which of the
# differences the mesh-contact model makes. Writes bench/results/peer-flow-<plate>[-ours-stl]-<date>.json and
# prints the comparison. --liggghts-flat moving: LIGGGHTS' flat plate as a turning mesh (fix
# move/mesh, as its cross-hatched plate) instead of a static mesh with a surface velocity: which of
# the differences LIGGGHTS' moving-mesh contacts make (result peer-flow-flat-liggghts-moving-<date>).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
cache=$build/peer-cache
deck_src=${DEM_PEER_DECK:-$root/../shared/peers/liggghts}
plate=flat; ours_plate=""; lig_flat=surface; copies=3; spin=0.8; average=0.5; load=600; rpm=1000
while [ $# -gt 0 ]; do
  case "$1" in
    --plate) plate=$2; shift ;;
    --ours-plate) ours_plate=$2; shift ;;
    --liggghts-flat) lig_flat=$2; shift ;;
    --copies) copies=$2; shift ;;
    --spin) spin=$2; shift ;;
    --average) average=$2; shift ;;
    --load) load=$2; shift ;;
    --rpm) rpm=$2; shift ;;
    *) echo "usage: $0 [--plate flat|hatched] [--ours-plate hatched|stl|stl-liggghts|flat-stl] [--copies N] [--spin S] [--average S] [--load G] [--rpm R]" >&2
       exit 2 ;;
  esac
  shift
done
[ -n "$ours_plate" ] || ours_plate=$plate
case "$plate/$ours_plate" in
  flat/flat | flat/flat-stl | hatched/hatched | hatched/stl | hatched/stl-liggghts) ;;
  *) echo "--ours-plate $ours_plate does not go with --plate $plate (allowed: flat/flat, flat/flat-stl, hatched/hatched, hatched/stl, hatched/stl-liggghts)" >&2
     exit 2 ;;
esac
suffix=""; [ "$ours_plate" = "$plate" ] || suffix="-ours-$ours_plate"
case "$lig_flat" in surface | moving) ;; *) echo "--liggghts-flat must be surface or moving" >&2; exit 2 ;; esac
lig_suffix=""; [ "$plate" = flat ] && [ "$lig_flat" = moving ] && lig_suffix="-moving"
# the values as numbers (600.0 is 600): the cache's and the results' names are made of them
canon=$(python3 -c "import sys; g, r, s, a = map(float, sys.argv[1:]); ok = 10 <= g <= 2000 and 0 < r <= 5000 and s > 0 and a > 0
print(f'{g:g} {r:g} {s:g} {a:g}' if ok else '')" "$load" "$rpm" "$spin" "$average" 2> /dev/null || true)
[ -n "$canon" ] || { echo "--load must be 10-2000 g, --rpm in (0, 5000], --spin and --average > 0 (got '$load', '$rpm', '$spin', '$average')" >&2; exit 2; }
read -r load rpm spin average <<< "$canon"
if [ "$plate" = flat ] && [ "$lig_flat" = surface ] && [ "$rpm" != 1000 ]; then
  echo "--rpm other than 1000 on the flat plate needs --liggghts-flat moving (the deck's surface velocity is 1000 rpm)" >&2
  exit 2
fi
source "$root/bench/peer_common.sh"
npart=$(python3 -c "print(round($load / 1000 / (1500 * 4 / 3 * 3.141592653589793 * 0.002**3)))")
tag=${plate}${load}_hooke
if [ ! -f "restart/${tag}_settled.dump" ]; then
  echo "LIGGGHTS: filling and settling $tag" >&2
  liggghts -var plate $plate -var npart $npart -var tag $tag $law -in in.settle_dump -log logs/settle_$tag.log \
    -echo none > logs/settle_$tag.screen 2>&1
fi
speed=""; [ "$rpm" = 1000 ] || speed="_rpm$rpm"
[ "$spin" = 0.8 ] && [ "$average" = 0.5 ] || speed="${speed}_spin${spin}_avg${average}"
extra="-var rpm $rpm"; [ $plate = flat ] && [ -z "$lig_suffix" ] && extra="$extra -var surfvel 1 -var rot 0"
nframe=$(python3 -c "print(round(0.01 / 1.8561093e-5))")
runs=()
for k in $(seq 1 "$copies"); do
  lj=flow/liggghts${lig_suffix}_${tag}${speed}_$k.json; oj=flow/ours${suffix#-ours}_${tag}${speed}_$k.json
  if [ ! -f "$lj" ]; then
    echo "LIGGGHTS copy $k: ${spin} s spin-up + ${average} s of frames (2 ranks)" >&2
    /usr/bin/python3 "$root/bench/peer_flow.py" make-data "restart/${tag}_settled.dump" $k flow/copy_${tag}_$k.data
    rm -f flow/liggghts_$k.dump
    mpirun --allow-run-as-root --oversubscribe -np 2 liggghts -var plate $plate -var data flow/copy_${tag}_$k.data \
      -var tspin $spin -var tavg $average -var nframe $nframe -var out flow/liggghts_$k.dump $law $extra \
      -in in.flow -log logs/flow${lig_suffix}_${tag}${speed}_$k.log -echo none > logs/flow${lig_suffix}_${tag}${speed}_$k.screen 2>&1
    /usr/bin/python3 "$root/bench/peer_flow.py" reduce flow/liggghts_$k.dump $plate "$lj"
    rm -f flow/liggghts_$k.dump
  fi
  if [ ! -f "$oj" ]; then
    echo "ours copy $k: ${spin} s spin-up + ${average} s of frames (2 threads)" >&2
    "$engine" flow --dump "restart/${tag}_settled.dump" --plate $ours_plate --rpm $rpm --threads 2 --jitter-seed $k --spin-s $spin \
      --average-s $average --frame-s 0.01 --out flow/ours_$k.dump 2> logs/ours${suffix#-ours}_flow_${tag}${speed}_$k.log
    /usr/bin/python3 "$root/bench/peer_flow.py" reduce flow/ours_$k.dump $plate "$oj"
    rm -f flow/ours_$k.dump
  fi
  runs+=("$lj" "$oj")
done
mkdir -p "$root/bench/results"
at=""; [ "$load" = 600 ] && [ "$rpm" = 1000 ] || at="-${load}g-${rpm}rpm"
out=$root/bench/results/peer-flow-$plate$at$suffix${lig_suffix:+-liggghts$lig_suffix}-$(date -u +%Y%m%dT%H%M%SZ).json
/usr/bin/python3 "$root/bench/peer_flow.py" compare "$out" "${runs[@]}"
echo "written to $out"
