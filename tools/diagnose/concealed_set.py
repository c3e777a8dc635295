#!/usr/bin/env python3
"""Recordings with concealed effects, to prove the diagnosis on data whose answer is known (issue 18).

  concealed_set.py make SPHERONIZER OUT [--size reduced|full] [--split dev|eval|all]
  concealed_set.py make-liggghts SPHERONIZER OUT
  concealed_set.py evaluate SPHERONIZER OUT [--split dev|eval|all] [--z-threshold Z] [--locate-only] [--only CASE,...]
  concealed_set.py thresholds OUT [--split dev]

`make` writes OUT/<case>/ for every case: a recording made by `spheronizer record` from the
baseline model with the case's effects switched on (`--effect`, the candidate library's names and
units) and another packing than the diagnosis's, and truth.json (the effects and values, the split,
the engine). The cases: every effect of the library at a weak and a strong value, three controls
(the baseline itself, other packings), two cases with two effects at once. The development split
(used to set the thresholds) holds, per effect, one of its two strengths (alternating), the first
control and the first pair; the evaluation split the rest, never used to set anything.

`make-liggghts` writes OUT/<case>/ the same way from flows LIGGGHTS 3.8 made (Debian's `liggghts`,
2 MPI ranks): the peer deck's case (shared/peers/liggghts: its law, pellets, time step and
cross-hatched mesh) at the reduced process, filled and settled by LIGGGHTS, with a concealed
effect in LIGGGHTS' own terms (tools/diagnose/liggghts/in.concealed), its dump frames seen through
our camera with the same noise (`spheronizer record --from-liggghts`), and OUT/model.toml our
engine's model of that deck (hooke, e 0.25, mu 1, the deck's mesh with LIGGGHTS' mesh contact).
Every LIGGGHTS case is in the evaluation split: the thresholds never saw them.

`evaluate` runs `spheronizer diagnose` on every case of a split and writes OUT/evaluation_<split>.csv
and .md: the concealed effect and truth, what the tool named first, the rank of the truth, the
fitted value and its error, the misfit before and after on the unused frames, the simulations and
the wall time."""
import csv
import json
import math
import os
import subprocess
import sys
import time

# effect: (weak, strong) in the candidate's parameter unit (candidates.hpp)
EFFECTS = {
    "rolling_resistance": (0.03, 0.1),
    "cohesion": (3000.0, 12000.0),
    "size_distribution": (0.2, 0.4),
    "wall_friction": (0.5, 0.25),
    "plate_friction": (0.6, 0.35),
    "particle_friction": (0.5, 0.25),
    "restitution": (0.45, 0.7),
    "restitution_speed_dependence": (1e4, 4e4),
    "stiffness": (0.4, 1.6),
    "drag": (5.0, 15.0),
}
PAIRS = [("plate_friction", 0.5, "rolling_resistance", 0.05), ("wall_friction", 0.4, "cohesion", 6000.0)]

CAMERAS = {
    "reduced": """[process]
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
""",
    "full": """[process]
ROT_rpm = 1000
LOAD_g = 600
plate_start = "full speed from rest"

[camera]
sector_deg = [-45, 45]
wall_radius_mm = 150
depth_of_view_mm = 8
frame_interval_s = 0.005
first_frame_s = 1.0
frames = 100
z_zero = "groove_floor"
velocity_noise_abs_m_s = 0.01
velocity_noise_rel = 0.03
""",
}
MODELS = {
    "reduced": "[time]\nsettle_s = 0.1\n[run]\nthreads = 2\n",
    "full": "[material]\nmodel = \"walton_braun\"\n[time]\nsettle_s = 0.2\n[run]\nthreads = 2\n",
}
RELAX = {"reduced": 0.45, "full": 0.4}


# LIGGGHTS' cases: (name, effects in the candidate library's names, LIGGGHTS variables)
LIGGGHTS_CASES = [
    ("liggghts_control", [], {}),
    ("liggghts_plate_friction", [["plate_friction", 0.6]], {"mu_plate": 0.6}),
    ("liggghts_particle_friction", [["particle_friction", 0.5]], {"mu_pp": 0.5}),
    ("liggghts_rolling_resistance", [["rolling_resistance", 0.06]], {"rolling": "cdt", "mu_r": 0.06}),
    ("liggghts_wall_friction", [["wall_friction", 0.4]], {"mu_wall": 0.4}),
]
LIGGGHTS_DT = 1.8561093e-05  # the deck's in.params
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def liggghts_model(deck):
    return f"""# our engine's model of the LIGGGHTS deck's case (bench/peer_engine.cpp's, at the reduced process)
[material]
model = "hooke"
[process]
CoR = 0.25
CoF = 1.0
[geometry]
plate = "stl"
plate_stl = "{deck}/meshes/plate_hatched.stl"
mesh_contact = "liggghts"
lid_height = 238.5
[time]
dt = {LIGGGHTS_DT!r}
skin = 3.0
settle_s = 0.1
[run]
threads = 2
"""


def make_liggghts(tool, out):
    import shutil
    for exe in ("liggghts", "mpirun"):
        if shutil.which(exe) is None:
            sys.exit(f"{exe} not found: sudo apt-get install -y liggghts openmpi-bin")
    os.makedirs(out, exist_ok=True)
    deck = os.path.join(os.path.abspath(out), "deck")
    src = os.environ.get("DEM_PEER_DECK", os.path.join(ROOT, "..", "shared", "peers", "liggghts"))
    if not os.path.exists(os.path.join(deck, "in.params")):
        shutil.copytree(src, deck, dirs_exist_ok=True)
        os.chmod(deck, 0o755)  # the shared deck is read-only: its copy is not
        for root, dirs, files in os.walk(deck):
            for n in dirs + files:
                os.chmod(os.path.join(root, n), 0o755 if n in dirs else 0o644)
    os.makedirs(os.path.join(deck, "meshes"), exist_ok=True)
    shutil.copy(os.path.join(HERE, "liggghts", "in.concealed"), deck)
    if not os.path.exists(os.path.join(deck, "meshes", "plate_hatched.stl")):
        subprocess.run(["python3", "tools/make_plate.py", "meshes"], cwd=deck, check=True, capture_output=True)
    cam = CAMERAS["reduced"]
    def key(name):
        for line in cam.splitlines():
            if line.startswith(name + " ="):
                return float(line.split("=")[1])
    interval, first, frames = key("frame_interval_s"), key("first_frame_s"), int(key("frames"))
    load = key("LOAD_g")
    rpm = key("ROT_rpm")
    nframe = round(interval / LIGGGHTS_DT)
    nspin = nframe * round(first / (nframe * LIGGGHTS_DT))
    # the camera at the times LIGGGHTS can give: whole steps
    cam = cam.replace(f"frame_interval_s = {interval:g}", f"frame_interval_s = {nframe * LIGGGHTS_DT!r}")
    cam = cam.replace(f"first_frame_s = {first:g}", f"first_frame_s = {nspin * LIGGGHTS_DT!r}")
    open(os.path.join(out, "camera.toml"), "w").write(cam)
    open(os.path.join(out, "model.toml"), "w").write(liggghts_model(deck))
    names = [c[0] for c in LIGGGHTS_CASES]
    json.dump({"size": "reduced", "relax_s": RELAX["reduced"], "engine": "liggghts", "cases": names},
              open(os.path.join(out, "set.json"), "w"))
    npart = round(load / 1000 / (1500 * 4 / 3 * 3.141592653589793 * 0.002**3))
    for name, effects, var in LIGGGHTS_CASES:
        d = os.path.join(out, name)
        if os.path.exists(os.path.join(d, "truth.json")):
            continue
        print("make (LIGGGHTS):", name, file=sys.stderr)
        frames_dump = os.path.join(deck, f"frames_{name}.dump")
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", "liggghts", "-in", "in.concealed",
               "-var", "npart", str(npart), "-var", "rpm", repr(rpm), "-var", "nspin", str(nspin), "-var", "nframe",
               str(nframe), "-var", "nframes", str(frames), "-var", "out", frames_dump, "-log", f"log_{name}.lammps",
               "-echo", "none"]
        for k, v in var.items():
            cmd += ["-var", k, str(v)]
        t0 = time.time()
        r = subprocess.run(cmd, cwd=deck, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"{name}: LIGGGHTS failed: {(r.stdout + r.stderr)[-1500:]}")
        lig_s = time.time() - t0
        r = subprocess.run([tool, "record", "--from-liggghts", frames_dump, "--dt", repr(LIGGGHTS_DT), "--camera",
                            os.path.join(out, "camera.toml"), "--out", d, "--noise-seed", "77"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"{name}: {r.stderr[-1500:]}")
        os.remove(frames_dump)
        json.dump({"engine": "liggghts", "name": name, "effects": effects, "split": "eval",
                   "liggghts_variables": var, "liggghts_wall_time_s": round(lig_s)},
                  open(os.path.join(d, "truth.json"), "w"), indent=1)


def cases(out=None):
    if out and os.path.exists(os.path.join(out, "set.json")):
        names = json.load(open(os.path.join(out, "set.json"))).get("cases")
        if names:
            return [json.load(open(os.path.join(out, n, "truth.json"))) for n in names
                    if os.path.exists(os.path.join(out, n, "truth.json"))]
    out = []
    for i, (effect, (weak, strong)) in enumerate(EFFECTS.items()):
        for j, value in enumerate((weak, strong)):
            split = "dev" if (i + j) % 2 == 0 else "eval"
            out.append({"name": f"{effect}_{'weak' if j == 0 else 'strong'}", "effects": [[effect, value]], "split": split})
    for k, seed in enumerate((7, 8, 9)):
        out.append({"name": f"control_{k + 1}", "effects": [], "split": "dev" if k == 0 else "eval", "seed": seed})
    for k, (a, va, b, vb) in enumerate(PAIRS):
        out.append({"name": f"pair_{a}_{b}", "effects": [[a, va], [b, vb]], "split": "dev" if k == 0 else "eval"})
    return out


def args_of(argv):
    opts = {"--size": "reduced", "--split": "all", "--z-threshold": None, "--only": None}
    flags = {"--locate-only": False}
    pos = []
    i = 0
    while i < len(argv):
        if argv[i] in flags:
            flags[argv[i]] = True
            i += 1
        elif argv[i] in opts:
            opts[argv[i]] = argv[i + 1]
            i += 2
        else:
            pos.append(argv[i])
            i += 1
    opts.update(flags)
    return pos, opts


def make(tool, out, size, split):
    os.makedirs(out, exist_ok=True)
    open(os.path.join(out, "camera.toml"), "w").write(CAMERAS[size])
    open(os.path.join(out, "model.toml"), "w").write(MODELS[size])
    json.dump({"size": size, "relax_s": RELAX[size]}, open(os.path.join(out, "set.json"), "w"))
    for c in cases():
        if split != "all" and c["split"] != split:
            continue
        d = os.path.join(out, c["name"])
        if os.path.exists(os.path.join(d, "truth.json")):
            continue
        cmd = [tool, "record", "--config", os.path.join(out, "model.toml"), "--camera", os.path.join(out, "camera.toml"),
               "--out", d, "--set", f"run.seed={c.get('seed', 7)}", "--noise-seed", "77"]
        for e, v in c["effects"]:
            cmd += ["--effect", f"{e}={v}"]
        print("make:", c["name"], file=sys.stderr)
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"{c['name']}: {r.stderr[-1500:]}")
        json.dump({"engine": "ours", **c}, open(os.path.join(d, "truth.json"), "w"), indent=1)


def evaluate(tool, out, split, z_threshold, locate_only=False, only=None):
    size = json.load(open(os.path.join(out, "set.json")))
    rows = []
    for c in cases(out):
        if split != "all" and c["split"] != split:
            continue
        if only and c["name"] not in only:
            continue
        d = os.path.join(out, c["name"])
        if not os.path.exists(os.path.join(d, "truth.json")):
            continue
        res = os.path.join(out, "diagnosis_" + c["name"])
        if not os.path.exists(os.path.join(res, "diagnosis.json")):
            cmd = [tool, "diagnose", "--recording", d, "--config", os.path.join(out, "model.toml"), "--out", res,
                   "--relax-s", str(size["relax_s"])]
            if z_threshold:
                cmd += ["--z-threshold", z_threshold]
            if locate_only:
                cmd += ["--locate-only"]
            print("diagnose:", c["name"], file=sys.stderr)
            t0 = time.time()
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                print(f"{c['name']}: diagnose failed: {r.stderr[-800:]}", file=sys.stderr)
                continue
        j = json.load(open(os.path.join(res, "diagnosis.json")))
        named = [x["effect"] for x in j["candidates"]]
        fit = j.get("fit") or {}
        truth = c["effects"]
        row = {"case": c["name"], "split": c["split"], "engine": c.get("engine", "ours"),
               "truth": "; ".join(f"{e}={v}" for e, v in truth) or "none (control)", "verdict": j["verdict"],
               "named_first": named[0] if named else "", "simulations": j["simulations"],
               "wall_time_s": round(j["wall_time_s"]), "misfit_before": fit.get("misfit_before_unused_frames", ""),
               "misfit_after": fit.get("misfit_after_unused_frames", "")}
        ranks, errors, within = [], [], []
        fitted = dict(zip(fit.get("effects", []), fit.get("values", [])))
        for e, v in truth:
            ranks.append(str(named.index(e) + 1) if e in named else "-")
            if e in fitted and v != 0:
                errors.append(f"{fitted[e]:.4g} ({100 * (fitted[e] - v) / v:+.0f} %)")
                within.append(abs(fitted[e] - v) <= 0.25 * abs(v))
            else:
                errors.append("-")
                within.append(False)
        row["rank_of_truth"] = ", ".join(ranks)
        row["fitted"] = ", ".join(errors)
        drop = fit.get("misfit_drop")
        row["misfit_drop"] = f"{100 * drop:.0f} %" if isinstance(drop, (int, float)) else ""
        # the bar: the concealed effect ranked first (a pair: both in the first two), its
        # parameter within 25 %, the misfit on unused frames down by >= 70 %, within 30 minutes;
        # a control: clean
        why = []
        located_only = j["verdict"] == "mismatch" and not j["candidates"] and not fit
        if truth and located_only:
            why.append("located only (--locate-only: not explained)")
        elif truth:
            if j["verdict"] == "clean":
                why.append("not seen")
            else:
                top = set(named[:len(truth)])
                if not all(e in top for e, _ in truth):
                    why.append("not ranked first")
                if not all(within):
                    why.append("not within 25 %")
                if not (isinstance(drop, (int, float)) and drop >= 0.7):
                    why.append("misfit drop < 70 %")
        elif j["verdict"] != "clean":
            why.append("control not clean")
        if j["wall_time_s"] > 1800:
            why.append("over 30 min")
        row["meets_bar"] = "yes" if not why else "no: " + ", ".join(why)
        rows.append(row)
    keys = ["case", "split", "engine", "truth", "verdict", "named_first", "rank_of_truth", "fitted", "misfit_before",
            "misfit_after", "misfit_drop", "simulations", "wall_time_s", "meets_bar"]
    with open(os.path.join(out, f"evaluation_{split}.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(out, f"evaluation_{split}.md"), "w") as f:
        f.write("| " + " | ".join(keys) + " |\n|" + "---|" * len(keys) + "\n")
        for r in rows:
            f.write("| " + " | ".join(str(r[k]) for k in keys) + " |\n")
    print(open(os.path.join(out, f"evaluation_{split}.md")).read())


def thresholds(out, split):
    """The verdicts the located observables give at each z threshold (from located.csv's z, no new
    runs): the largest |z| of every case, and per threshold the controls clean and the effects
    seen. The threshold is fixed on the development split: the smallest on the grid at which every
    control is clean with its largest |z| at most 80 % of it."""
    grid = [3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 8.0]
    rows = []
    for c in cases(out):
        if split != "all" and c["split"] != split:
            continue
        f = os.path.join(out, "diagnosis_" + c["name"], "located.csv")
        if not os.path.exists(f):
            continue
        z = [abs(float(r["z"])) for r in csv.DictReader(open(f)) if r["z"] not in ("", "nan", "null")]
        z = sorted((v for v in z if math.isfinite(v)), reverse=True) or [0.0]
        rows.append((c["name"], bool(c["effects"]), z))
    lines = ["| case | effect concealed | largest |z| | " + " | ".join(f"differ at {g:g}" for g in grid) + " |",
             "|---|---|---|" + "---|" * len(grid)]
    for name, effect, z in rows:
        lines.append(f"| {name} | {'yes' if effect else 'no (control)'} | {z[0]:.2f} | " +
                     " | ".join(str(sum(1 for v in z if v > g)) for g in grid) + " |")
    chosen = None
    if not any(not effect for _, effect, _ in rows):
        grid = []  # no control diagnosed: nothing to fix the threshold on
    for g in grid:
        if all(z[0] <= 0.8 * g for _, effect, z in rows if not effect):
            chosen = g
            break
    seen = sum(1 for _, effect, z in rows if effect and chosen and z[0] > chosen)
    total = sum(1 for _, effect, _ in rows if effect)
    lines.append("")
    lines.append(f"chosen z threshold: {chosen} (controls clean with a 20 % margin); effects seen at it: {seen} of {total}")
    text = "\n".join(lines) + "\n"
    open(os.path.join(out, f"thresholds_{split}.md"), "w").write(text)
    print(text)


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "thresholds":
        pos, opts = args_of(sys.argv[2:])
        thresholds(pos[0], opts["--split"] if opts["--split"] != "all" else "dev")
        return
    if len(sys.argv) < 4 or sys.argv[1] not in ("make", "make-liggghts", "evaluate"):
        sys.exit(__doc__)
    pos, opts = args_of(sys.argv[2:])
    tool, out = pos[0], pos[1]
    if sys.argv[1] == "make":
        make(tool, out, opts["--size"], opts["--split"])
    elif sys.argv[1] == "make-liggghts":
        make_liggghts(tool, out)
    else:
        evaluate(tool, out, opts["--split"], opts["--z-threshold"], opts["--locate-only"],
                 opts["--only"].split(",") if opts["--only"] else None)


if __name__ == "__main__":
    main()
