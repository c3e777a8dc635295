#!/usr/bin/env python3
"""End to end: `spheronizer record` makes two recordings of a reduced case (100 g, 1500 rpm, 60
frames from 0.6 s after the plate started): a control (the model itself, another packing) and one
with a concealed change of the pellet-plate friction (0.4 instead of 1); `spheronizer diagnose`
compares each with the model (3 packings; the control: locate only; the control again against the
model run as its quarter wedge, geometry.quarter_wedge, which must also be clean). Checked here, from the files
alone: the seen count per frame against tracks.csv's rows; every z recomputed from located.csv's
own columns; the verdict from the rows; the control reported clean with nothing named;
the concealed change located where the physics puts it (pellets that slip more on the plate move
slower above it: mean u_theta in the lowest band below the model's), plate_friction ranked first
as a recalibration, its fitted value within 40 % of the truth (this reduced case's tolerance; the
full-size proof set is the issue's), the misfit on the frames the fit did not use lower after the
fit than before, and improved_model.toml carrying the fitted friction."""
import csv
import json
import math
import os
import subprocess
import sys

tool, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
camera = os.path.join(work, "camera.toml")
open(camera, "w").write("""[process]
ROT_rpm = 1500
LOAD_g = 100
plate_start = "full speed from rest"

[camera]
sector_deg = [-45, 45]
wall_radius_mm = 150
depth_of_view_mm = 8
frame_interval_s = 0.005
first_frame_s = 0.6
frames = 60
z_zero = "groove_floor"
velocity_noise_abs_m_s = 0.01
velocity_noise_rel = 0.03
""")
model = os.path.join(work, "model.toml")
open(model, "w").write("[time]\nsettle_s = 0.1\n[run]\nthreads = 2\n")


def run(*args):
    r = subprocess.run([tool, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"FAIL: {' '.join(args)} exited {r.returncode}:\n{r.stderr[-2000:]}")
    return r.stderr


def refused(*args):
    r = subprocess.run([tool, *args], capture_output=True, text=True)
    return r.returncode != 0, r.stderr


run("record", "--config", model, "--camera", camera, "--out", f"{work}/control", "--set", "run.seed=7")
run("record", "--config", model, "--camera", camera, "--out", f"{work}/friction", "--set", "pair.particle_plate.CoF=0.4",
    "--set", "run.seed=7")
failures = []
results = {}
# control_wedge: the control recording (whole vessel) against the model run as its quarter wedge
cases = {"control": ("control", ["--locate-only"]), "friction": ("friction", ["--relax-s", "0.45"]),
         "control_wedge": ("control", ["--locate-only", "--set", "geometry.quarter_wedge=1"])}
for case, (recording, extra) in cases.items():
    out = f"{work}/diag_{case}"
    run("diagnose", "--recording", f"{work}/{recording}", "--config", model, "--out", out, *extra)
    rows = list(csv.DictReader(open(f"{out}/located.csv")))
    def no_constant(c):
        raise ValueError(f"diagnosis.json holds the bare token {c}")
    d = json.load(open(f"{out}/diagnosis.json"), parse_constant=no_constant)
    thr = d["z_threshold"]
    tracks = list(csv.DictReader(open(f"{work}/{recording}/tracks.csv")))
    seen_all = [r for r in rows if r["observable"] == "seen_per_frame" and r["band"] == "all"][0]
    if abs(float(seen_all["recording"]) - len(tracks) / 60.0) > 1e-9:
        failures.append(f"{case}: seen per frame {seen_all['recording']} != {len(tracks)} rows / 60 frames")
    flagged = 0
    for r in rows:
        if r["z"] == "nan":
            if r["differs"] != "0":
                failures.append(f"{case}: {r['observable']} {r['band']} differs without a z")
            continue
        z = (float(r["recording"]) - float(r["model"])) / float(r["sigma"])
        if not math.isclose(z, float(r["z"]), rel_tol=1e-9, abs_tol=1e-12):
            failures.append(f"{case}: z of {r['observable']} {r['band']}: {r['z']} vs {z} from its columns")
        if (abs(z) > thr) != (r["differs"] == "1"):
            failures.append(f"{case}: {r['observable']} {r['band']}: |z| {abs(z):.2f} vs threshold {thr}, differs {r['differs']}")
        flagged += r["differs"] == "1"
    if (d["verdict"] == "clean") != (flagged == 0) or len(d["located"]) != flagged:
        failures.append(f"{case}: verdict {d['verdict']} with {flagged} flagged rows, {len(d['located'])} located")
    results[case] = (rows, flagged, d)

for case in ("control", "control_wedge"):
    rows, flagged, d = results[case]
    if d["verdict"] != "clean" or d["candidates"]:
        failures.append(f"{case}: verdict {d['verdict']}, {flagged} of {len(rows)} observables flagged, {len(d['candidates'])} candidates named")
# the wedge's camera sees one copy of a pellet: a sector wider than 90 degrees is refused, naming the key
wide = os.path.join(work, "camera_wide.toml")
open(wide, "w").write(open(camera).read().replace("sector_deg = [-45, 45]", "sector_deg = [-60, 45]"))
no, message = refused("record", "--config", model, "--camera", wide, "--out", f"{work}/wide", "--set",
                      "geometry.quarter_wedge=1")
if not no or "geometry.quarter_wedge" not in message or "[-60, 45]" not in message:
    failures.append(f"a 105-degree camera in the wedge: not refused by name ({message.strip()[-300:]})")
rows, flagged, d = results["friction"]
low = [r for r in rows if r["observable"] == "mean_u_theta" and r["band"].startswith("z 0-")][0]
if d["verdict"] != "mismatch" or low["differs"] != "1" or not float(low["recording"]) < float(low["model"]):
    failures.append(f"friction: verdict {d['verdict']}, lowest band mean u_theta {low['recording']} vs model {low['model']} (differs {low['differs']})")
cands = d["candidates"]
fit = d["fit"] or {}
if not cands or cands[0]["effect"] != "plate_friction" or cands[0]["kind"] != "recalibration":
    failures.append(f"friction: ranked first {cands[0]['effect'] if cands else None}, not plate_friction")
else:
    v = cands[0]["value"]
    if not abs(v - 0.4) <= 0.4 * 0.4:
        failures.append(f"friction: fitted plate CoF {v} not within 40 % of 0.4")
    toml = open(f"{work}/diag_friction/improved_model.toml").read()
    if f"CoF = {v}" not in toml.split("[pair.particle_plate]")[1].split("[")[0] and f"CoF = {v:.17g}" not in toml:
        failures.append("friction: improved_model.toml does not carry the fitted plate friction")
if not (fit.get("misfit_after_unused_frames", 1e99) < fit.get("misfit_before_unused_frames", 0)):
    failures.append(f"friction: misfit on unused frames {fit.get('misfit_before_unused_frames')} -> {fit.get('misfit_after_unused_frames')}")
print(f"plate friction fitted {cands[0]['value'] if cands else None} (truth 0.4), misfit on unused frames "
      f"{fit.get('misfit_before_unused_frames')} -> {fit.get('misfit_after_unused_frames')}, {d['simulations']} simulations")
print(f"control: {results['control'][1]} of {len(results['control'][0])} flagged (the wedge's model: "
      f"{results['control_wedge'][1]}); friction: {flagged} flagged, "
      f"lowest band u_theta {float(low['recording']):.3f} vs {float(low['model']):.3f} m/s (z {float(low['z']):.1f})")
if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("OK")
