#!/usr/bin/env python3
"""Turn the LIGGGHTS dumps of one run into plain text tables and print a contact-event summary.
usage: python3 convert.py TAG      (reads runs/traj_TAG.dump, runs/contacts_TAG.dump written by run_all.sh)
writes runs/traj_TAG.txt, runs/contacts_TAG.txt"""
import sys
DT = 1e-6
tag = sys.argv[1]

def blocks(path):
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1]); n = int(lines[i + 3])
            rows = [lines[i + 9 + k].split() for k in range(n)]
            yield step, rows
            i += 9 + n
        else:
            i += 1

traj = {s: r[0] for s, r in blocks("runs/traj_%s.dump" % tag)}
cont = {s: r for s, r in blocks("runs/contacts_%s.dump" % tag)}

with open("runs/traj_%s.txt" % tag, "w") as f:
    f.write("# step t x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz ncontacts tri_ids(comma)\n")
    for s in sorted(traj):
        r = traj[s]
        c = cont.get(s, [])
        ids = ",".join(row[7] for row in c) if c else "-"
        f.write("%d %.6e %s %d %s\n" % (s, s * DT, " ".join(r[1:]), len(c), ids))

with open("runs/contacts_%s.txt" % tag, "w") as f:
    f.write("# step t tri_id cpx cpy cpz fx fy fz   (cp = closest point on the triangle; f = force on the pellet from this triangle)\n")
    for s in sorted(cont):
        for row in cont[s]:
            f.write("%d %.6e %s %s %s\n" % (s, s * DT, row[7], " ".join(row[0:3]), " ".join(row[9:12])))

# event summary: changes of the set of triangles in contact
prev = None
print("contact-set changes for", tag, "(step, t [ms], triangles, pellet x y z [mm])")
for s in sorted(traj):
    ids = tuple(sorted(int(row[7]) for row in cont.get(s, [])))
    if ids != prev:
        x, y, z = (float(v) * 1e3 for v in traj[s][1:4])
        print("  %6d %8.3f %-12s %8.4f %8.4f %8.4f" % (s, s * DT * 1e3, ",".join(map(str, ids)) or "-", x, y, z))
        prev = ids
