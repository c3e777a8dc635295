#!/bin/sh
# Re-run all single-pellet reference cases (needs the Debian package liggghts 3.8.0; ~1 s each, 1 process)
set -e
cd "$(dirname "$0")"
python3 make_stl.py floor_first stud_floor_first.stl > tri_ids_floor_first.txt
python3 make_stl.py top_first   stud_top_first.stl   > tri_ids_top_first.txt
mkdir -p runs
cp in.single_pellet stud_floor_first.stl stud_top_first.stl edge_roll.data corner_throw.data corner_oblique.data runs/
cd runs
while read tag stl data tend; do
  nice liggghts -in in.single_pellet -var STL "$stl" -var DATA "$data" -var TEND "$tend" -var TAG "$tag" > "log_$tag.txt" 2>&1
done <<LIST
a_edge_floor_first stud_floor_first.stl edge_roll.data 0.034
a_edge_top_first stud_top_first.stl edge_roll.data 0.034
b_corner_floor_first stud_floor_first.stl corner_throw.data 0.060
b_corner_top_first stud_top_first.stl corner_throw.data 0.060
c_corner_oblique_floor_first stud_floor_first.stl corner_oblique.data 0.034
c_corner_oblique_top_first stud_top_first.stl corner_oblique.data 0.034
LIST
rm -f log.liggghts in.single_pellet stud_floor_first.stl stud_top_first.stl edge_roll.data corner_throw.data corner_oblique.data
cd ..
for tag in a_edge_floor_first a_edge_top_first b_corner_floor_first b_corner_top_first c_corner_oblique_floor_first c_corner_oblique_top_first; do
  python3 convert.py "$tag" > "runs/events_$tag.txt"
  rm -f "runs/traj_$tag.dump" "runs/contacts_$tag.dump"
  # the repository keeps every 100th step of the trajectory (the tests compare there) and the
  # contact-set changes at the dump's 10-step resolution; the per-contact lines stay out
  awk 'NR == 1 || ($1 % 100 == 0)' "runs/traj_$tag.txt" > "runs/traj_$tag.tmp" && mv "runs/traj_$tag.tmp" "runs/traj_$tag.txt"
  rm -f "runs/contacts_$tag.txt"
done
