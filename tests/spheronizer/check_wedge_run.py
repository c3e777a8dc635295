#!/usr/bin/env python3
"""Checks a short spheronizer run in the quarter wedge (geometry.quarter_wedge = 1; its output
folder and the LOAD it was given, in g): a quarter of the load's pellets, none lost; the plate's
drive reported for the whole plate balances four times the energy the wedge's collisions take out
(the same 10 % as the whole vessel's short run: collisions straddling the window's ends are not
counted and a 0.1 s spin-up is not quite steady); every snapshot's pellet centres in the wedge
x > 0, y >= 0 or outside it by less than the fold margin (the skin, 1.5 PS = 3 mm); the spun-up
state written as the whole vessel the wedge stands for: four times the pellets, each atom's quarter
turn (x, y, vx, vy) -> (-y, x, -vy, vx) an atom of it, to the last bit of the dump's decimals."""
import json
import math
import sys
import xml.etree.ElementTree as ET

out, load_g = sys.argv[1], float(sys.argv[2])
s = json.load(open(f"{out}/summary.json"))
assert s["quarter_wedge"] is True, "summary.json does not say quarter_wedge"
pellet_kg = 1500 * 4 / 3 * math.pi * 0.002 ** 3  # REF's density and PS
assert s["particles"] == round(0.25 * load_g * 1e-3 / pellet_kg), (s["particles"], 0.25 * load_g * 1e-3 / pellet_kg)
assert s["lost_particles"] == 0, f"{s['lost_particles']} particles lost"
d = s["plate_drive"]
dissipated = sum(s["collision_dissipated_energy_J"][k]["mean"] * s["collisions"][k] for k in s["collisions"])
rate = 4 * dissipated / s["averaging_time_s"]
assert abs(rate - d["power_W"]) <= 0.1 * d["power_W"], (rate, d["power_W"])
pvd = ET.parse(f"{out}/particles.pvd").getroot()
files = [x.get("file") for x in pvd.iter("DataSet")]
assert files, "no snapshots"
worst = 0.0
for f in files:
    points = ET.parse(f"{out}/{f}").getroot().find(".//Points/DataArray").text.split()
    xs, ys = [float(v) for v in points[0::3]], [float(v) for v in points[1::3]]
    assert len(xs) == s["particles"], f
    for x, y in zip(xs, ys):
        worst = max(worst, math.hypot(min(x, 0.0), min(y, 0.0)))
assert worst <= 0.003, f"a pellet {worst * 1e3:.3g} mm outside the wedge (the fold margin is 3 mm)"
lines = open(f"{out}/spun_up_state.dump").read().split("ITEM: ATOMS ")[1].splitlines()
cols = lines[0].split()
atoms = [dict(zip(cols, row.split())) for row in lines[1:] if row.strip()]
assert len(atoms) == 4 * s["particles"], (len(atoms), s["particles"])
neg = lambda v: v[1:] if v.startswith("-") else "-" + v  # the decimals' sign: exact
keys = {(a["x"], a["y"], a["z"], a["vx"], a["vy"], a["radius"]) for a in atoms}
for a in atoms:
    turned = (neg(a["y"]), a["x"], a["z"], neg(a["vy"]), a["vx"], a["radius"])
    assert turned in keys, f"the quarter turn of atom {a['id']} is not in the spun-up state"
print(f"wedge run ok: {s['particles']} pellets, whole plate {d['power_W']:.4g} W against 4 x the wedge's "
      f"dissipation {rate:.4g} W; furthest outside the wedge {worst * 1e3:.3g} mm in {len(files)} snapshots; "
      f"spun-up state: {len(atoms)} atoms, four-fold")
