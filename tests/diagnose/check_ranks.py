#!/usr/bin/env python3
"""Past one machine (issue 18, part 6): `mpirun -np 2 spheronizer diagnose|sweep` shares the
simulations over two ranks and gives the result of one process, bit for bit. A tiny case (20-30 g,
short windows) made here: a recording with a concealed plate friction diagnosed by one process with
2 threads and by 2 ranks with 1 thread each (every output file compared, the wall times aside); a
three-case sweep by one process and by 2 ranks (tables and summaries compared). Checked too: rank 1
ran simulations (its progress lines), and a command that is one simulation refuses mpirun's ranks."""
import json
import os
import shutil
import subprocess
import sys

tool, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)  # a sweep keeps finished cases: every run starts from nothing
os.makedirs(work, exist_ok=True)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
mpirun = ["mpirun", "-np", "2"]
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def run(cmd, log):
    with open(os.path.join(work, log), "w") as f:
        r = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, env=env, cwd=work)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({r.returncode}): see {os.path.join(work, log)}:\n" +
                 open(os.path.join(work, log)).read()[-2000:])
    return open(os.path.join(work, log)).read()


def same_file(a, b, drop=()):
    la = [l for l in open(a).read().splitlines() if not any(d in l for d in drop)]
    lb = [l for l in open(b).read().splitlines() if not any(d in l for d in drop)]
    return la == lb


open(os.path.join(work, "camera.toml"), "w").write("""[process]
ROT_rpm = 1500
LOAD_g = 30
plate_start = "full speed from rest"

[camera]
sector_deg = [-60, 60]
wall_radius_mm = 150
depth_of_view_mm = 10
frame_interval_s = 0.005
first_frame_s = 0.25
frames = 24
z_zero = "groove_floor"
velocity_noise_abs_m_s = 0.01
velocity_noise_rel = 0.03
""")
open(os.path.join(work, "model.toml"), "w").write("[time]\nsettle_s = 0.05\n[run]\nthreads = 2\n")
run([tool, "record", "--config", "model.toml", "--camera", "camera.toml", "--out", "rec", "--effect",
     "plate_friction=0.4", "--noise-seed", "5"], "record.log")
run([tool, "diagnose", "--recording", "rec", "--config", "model.toml", "--out", "one", "--relax-s", "0.1"], "one.log")
two = run(mpirun + [tool, "diagnose", "--recording", "rec", "--config", "model.toml", "--set", "run.threads=1",
                    "--out", "two", "--relax-s", "0.1"], "two.log")
check("rank 1 of 2: diagnose: simulation" in two, "rank 1 ran some of the diagnosis's simulations")
j1 = json.load(open(os.path.join(work, "one", "diagnosis.json")))
check(j1["verdict"] == "mismatch" and j1["simulations"] > 10, f"the tiny case is a mismatch, explained and fitted ({j1['simulations']} simulations)")
files = ["located.csv", "before_after.csv", "speed_distribution.csv", "improved_model.toml"] + \
        [f"replica_{k}/tracks.csv" for k in (1, 2, 3)]
for f in files:
    check(same_file(os.path.join(work, "one", f), os.path.join(work, "two", f)), f"diagnose: {f} the same from 1 process and 2 ranks")
check(same_file(os.path.join(work, "one", "diagnosis.json"), os.path.join(work, "two", "diagnosis.json"), drop=("wall_time_s",)),
      "diagnose: diagnosis.json the same (wall time aside)")
check(same_file(os.path.join(work, "one", "report.md"), os.path.join(work, "two", "report.md"), drop=("s wall time",)),
      "diagnose: report.md the same (wall time aside)")

open(os.path.join(work, "tiny.toml"), "w").write(
    "[process]\nLOAD = 20\n[time]\nsettle_s = 0.05\naverage_s = 0.1\nspinup_min_s = 0.1\nspinup_max_s = 0.2\n[run]\nthreads = 1\n")
run([tool, "sweep", "--config", "tiny.toml", "--only", "REF,ROT-,CoR+", "--out", "sweep_one"], "sweep_one.log")
s2 = run(mpirun + [tool, "sweep", "--config", "tiny.toml", "--only", "REF,ROT-,CoR+", "--out", "sweep_two"], "sweep_two.log")
check("rank 1 of 2: sweep: running" in s2, "rank 1 ran a sweep case")
for f in ["table3.csv", "table4.csv", "directions.csv", "torus_shapes.csv"] + [f"{c}/summary.json" for c in ("REF", "ROT-", "CoR+")] + \
         [f"{c}/fields.csv" for c in ("REF", "ROT-", "CoR+")]:
    check(same_file(os.path.join(work, "sweep_one", f), os.path.join(work, "sweep_two", f), drop=("wall_time",)),
          f"sweep: {f} the same from 1 process and 2 ranks")

r = subprocess.run(mpirun + [tool, "run", "--config", "tiny.toml", "--out", "run_two"], capture_output=True, text=True,
                   env=env, cwd=work)
check(r.returncode != 0 and "only diagnose and sweep" in r.stderr, "spheronizer run under mpirun is refused with the reason")
sys.exit(1 if failures else 0)
