#!/usr/bin/env python3
"""The plate the spheronizer uses is the one asked for (geometry.plate = flat | stl, with
geometry.plate_stl and geometry.plate_stl_dz): 20 pellets (LOAD 1 g; 199, 10 g, on the hatched
mesh) dropped from the fill
lattice (centres at z = 1.5 r = 3 mm) onto a plate that does not turn (ROT 0), settled for 0.1 s;
where they rest is read from the VTU snapshots and compared with where that plate's surface is.

A pellet resting on a flat surface at height s sits at z = s + r - delta, 0 <= delta <= delta_max,
delta_max the deepest overlap of its first impact (the later ones carry less energy): the drop
h = 3 mm - r - s onto K1 = ST_wall = 800 N/m (REF) gives 1/2 K1 d^2 = m g (h + d), i.e.
d = (m g + sqrt((m g)^2 + 2 K1 m g h)) / K1 (35.7 um for h = 1 mm). After 0.1 s the bounces are
over (flight times shrink by e = 0.25 per bounce: about 10 ms in all), so the band is
[s + r - delta_max, s + r + 1 um].

  flat:          the analytic disk at z = 0: every pellet at 2 mm (a hatched plate would leave most
                 in its grooves, at sqrt(3) or sqrt(2) mm above the stud tops)
  stl, flat:     tools/make_plate_stl.py flat (its floor disk at z = 0 in the file) with
                 plate_stl_dz = -1 mm: every pellet at 1 mm
  stl, hatched:  tools/make_plate_stl.py hatched with the default plate_stl_dz = -1.5 mm (README: the
                 file's floor at z = 0 goes to the analytic plate's floor, stud tops at z = 0): no
                 pellet above a stud top (z <= r), the pellets beyond the last whole studs on the
                 floor at -1.5 mm + r, and some in the grooves (between the two)

usage: check_plates.py SPHERONIZER MAKE_PLATE_STL WORKDIR"""
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

R, G, RHO, K1 = 2e-3, 9.81, 1500.0, 800.0
M = RHO * 4.0 / 3.0 * math.pi * R**3


def delta_max(h):
    mg = M * G
    return (mg + math.sqrt(mg * mg + 2 * K1 * mg * h)) / K1


def run(tool, out, *settings, load_g=1, pellets=20):
    if os.path.exists(out):
        shutil.rmtree(out)
    args = [tool, "run", "--no-figures", "--out", out]
    for s in ("ROT=0", f"LOAD={load_g}", "threads=1", "time.settle_s=0.05", "time.spinup_min_s=0.05", "time.spinup_max_s=0.05",
              "average_s=0.05", "analysis.vtu_interval_s=0.05") + settings:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    summary = json.load(open(os.path.join(out, "summary.json")))
    assert summary["particles"] == summary["requested_particles"] == pellets, summary["particles"]
    assert summary["lost_particles"] == 0 and summary["tunnelled_particles"] == 0
    zs = []
    for f in sorted(os.listdir(os.path.join(out, "vtu"))):  # the snapshots at 0.1 s and after
        pts = ET.parse(os.path.join(out, "vtu", f)).getroot().find(".//Points/DataArray").text.split()
        zs.append([float(z) for z in pts[2::3]])
    assert len(zs) >= 2, zs
    return summary, zs


def in_band(zs, surface, what):
    lo, hi = surface + R - delta_max(1.5 * R - R - surface), surface + R + 1e-6
    for snap in zs:
        bad = [z for z in snap if not lo <= z <= hi]
        assert not bad, f"{what}: pellets at z = {[round(1e3 * z, 4) for z in bad]} mm, outside the band " \
                        f"[{1e3 * lo:.4f}, {1e3 * hi:.4f}] mm of a surface at {1e3 * surface:g} mm"
    print(f"{what}: all {len(zs[0])} pellets in [{1e3 * lo:.4f}, {1e3 * hi:.4f}] mm "
          f"(lowest {1e3 * min(zs[-1]):.4f}, highest {1e3 * max(zs[-1]):.4f})")


def main():
    tool, gen, work = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(work, exist_ok=True)
    flat_stl, hatched_stl = os.path.join(work, "plate_flat.stl"), os.path.join(work, "plate_hatched.stl")
    subprocess.run([sys.executable, gen, "flat", flat_stl], check=True, stderr=subprocess.DEVNULL)
    subprocess.run([sys.executable, gen, "hatched", hatched_stl], check=True, stderr=subprocess.DEVNULL)

    s, zs = run(tool, os.path.join(work, "flat"), "geometry.plate=flat")
    assert 'plate = \"flat\"' in s["configuration"]
    in_band(zs, 0.0, "plate = flat")

    s, zs = run(tool, os.path.join(work, "stl-flat"), "geometry.plate=stl", "geometry.plate_stl=" + flat_stl,
                "geometry.plate_stl_dz=-1")
    assert 'plate = \"stl\"' in s["configuration"] and "plate_stl_dz = -1\n" in s["configuration"]
    in_band(zs, -1e-3, "plate = stl (flat disk), plate_stl_dz = -1 mm")

    # 199 pellets: the fill's layer takes its sites in a random order, so some (about 7 %) land in
    # the rim beyond the last whole studs
    s, zs = run(tool, os.path.join(work, "stl-hatched"), "geometry.plate=stl", "geometry.plate_stl=" + hatched_stl,
                load_g=10, pellets=199)
    floor = -1.5e-3
    lo_floor = floor + R - delta_max(1.5 * R - R - floor)
    for snap in zs:
        assert max(snap) <= R + 1e-6, f"a pellet above the stud tops: z = {1e3 * max(snap):.4f} mm"
        on_floor = [z for z in snap if z < floor + R + 1e-6]
        assert on_floor and all(z >= lo_floor for z in on_floor), on_floor
        assert len([z for z in snap if floor + R + 0.5e-3 < z < R - 0.2e-3]) >= len(snap) // 2, snap
    print(f"plate = stl (hatched), default plate_stl_dz: {len(on_floor)} pellets on the floor at "
          f"{1e3 * min(on_floor):.4f}-{1e3 * max(on_floor):.4f} mm (band from {1e3 * lo_floor:.4f}), "
          f"none above {1e3 * max(zs[-1]):.4f} mm")


if __name__ == "__main__":
    main()
