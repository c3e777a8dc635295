#!/usr/bin/env python3
"""Checks a short spun-up spheronizer run (its output folder): no particle lost or tunnelled, the
summary's keys present, the fields CSV and the VTU snapshots consistent with the particle count."""
import csv
import json
import sys
import xml.etree.ElementTree as ET

out = sys.argv[1]
s = json.load(open(f"{out}/summary.json"))
for key in ("velocity", "collision_rate", "collision_force"):
    for part in s[key]:
        if isinstance(s[key][part], dict):
            assert {"mean", "std"} <= set(s[key][part]), (key, part)
assert s["particles"] == s["requested_particles"], "particles lost or not inserted"
assert s["lost_particles"] == 0, f"{s['lost_particles']} particles lost"
assert s["tunnelled_particles"] == 0, f"{s['tunnelled_particles']} particles tunnelled"
assert s["collisions"]["plate"] > 0 and s["collisions"]["particle"] > 0
rows = list(csv.DictReader(open(f"{out}/fields.csv")))
assert sum(int(r["samples"]) for r in rows) > 0
pvd = ET.parse(f"{out}/particles.pvd").getroot()
files = [d.get("file") for d in pvd.iter("DataSet")]
assert files, "no snapshots"
for f in files:
    piece = ET.parse(f"{out}/{f}").getroot().find(".//Piece")
    assert int(piece.get("NumberOfPoints")) == s["particles"], f
for fig in ("fig_velocity.png", "fig_residence.png", "fig_particle_collisions.png", "fig_geometry_collisions.png"):
    open(f"{out}/{fig}", "rb").read(8) == b"\x89PNG\r\n\x1a\n" or sys.exit(f"{fig} is not a PNG")
print(f"short run ok: {s['particles']} particles, {len(files)} snapshots, "
      f"{s['collisions']['plate']} plate and {s['collisions']['particle']} particle collisions")
