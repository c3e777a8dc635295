#!/usr/bin/env python3
"""One tiny run (20 pellets, REF at 1000 rpm, 0.05 s settling, spin-up limited to 0.05 s, 0.05 s of
averaging, one thread, DEM_ISA=sse2, a relative geometry.plate_stl given with --set from the work
folder) and its output folder against what README.md says of it:

- plate_profile.csv: one row per 1 mm annulus of the 150 mm plate (r_mm its middle), the counts
  summing to summary.json's plate collisions, each rate eq. 6 by hand, N / (pi (r_i^2 - r_{i-1}^2)
  dt N_p) in 1e-4 /(s mm^2), their mean over the annuli under the torus = summary's Ncf, the
  count-weighted mean force = summary's Fcf;
- wall_profile.csv: one row per 1 mm band of the 240 mm wall, each rate eq. 7 as printed,
  N / ((z_i - z_{i-1}) r_a dt N_p), and per true area (/ 2 pi), their means over the bands beside
  the torus = summary's Ncw (per true area) and wall_eq7_as_printed;
- the bins (fields.csv torus_cell, plate_profile.csv under_torus, wall_profile.csv beside_torus),
  chosen here again from fields.csv's samples as README.md says: the fewest cells holding 99 % of
  the samples (most visited first, ties by cell index r fastest), annuli with such a cell whose
  lower edge is below 2 r_p, bands with such a cell whose outer edge is beyond r_a - 2 r_p; Ncp the
  mean over the torus cells;
- config.toml: the resolved configuration (`spheronizer config` with the same settings), read back
  by `spheronizer config --config DIR/config.toml` to the same configuration, its paths absolute;
- run_info.json: exactly kernel_path (the one DEM_ISA asked for), threads, wall_time_s (not more than
  the run took), continued_from ("" for a fresh run);
- summary.json: the time step of the stiffest quarter-period / 10 (REF: the pair's unloading
  branch, pi/2 sqrt((m/2) / (K1/e^2)) / 10), the spin-up ended by the plateau rule at spinup_max_s
  in whole 0.05 s windows (round(0.05/dt) steps each; fewer than three windows cannot plateau), the
  averaging round(0.05/dt) steps.

The CSV files print 6 significant digits: 1e-5 relative; summary.json 10 digits.

usage: check_outputs.py SPHERONIZER WORKDIR"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time
import tomllib

SETTINGS = ["LOAD=1", "threads=1", "time.settle_s=0.05", "time.spinup_min_s=0.05", "time.spinup_max_s=0.05",
            "average_s=0.05", "analysis.vtu_interval_s=0", "geometry.plate_stl=plates/not_used.stl"]


def close(a, b, rel=1e-5):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


def flat(d, prefix=""):
    for k, v in d.items():
        yield from flat(v, prefix + k + ".") if isinstance(v, dict) else [(prefix + k, v)]


def config(tool, *args, cwd):
    out = subprocess.run([tool, "config", *args], check=True, capture_output=True, text=True, cwd=cwd).stdout
    return dict(flat(tomllib.loads(out)))


def main():
    tool, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    out = os.path.join(work, "out")
    sets = [a for s in SETTINGS for a in ("--set", s)]
    t0 = time.monotonic()
    p = subprocess.run([tool, "run", "--no-figures", *sets, "--out", "out"], cwd=work, capture_output=True, text=True,
                       env=dict(os.environ, DEM_ISA="sse2"))
    elapsed = time.monotonic() - t0
    assert p.returncode == 0, p.stderr
    s = json.load(open(os.path.join(out, "summary.json")))
    T, np_ = s["averaging_time_s"], s["particles"]
    assert np_ == 20 and s["lost_particles"] == 0

    # summary: the time step, the spin-up's end, the averaging window
    m = 1500 * 4 / 3 * math.pi * 0.002**3
    dt = 0.5 * math.pi * math.sqrt(0.5 * m / (800 / 0.25**2)) / 10
    assert close(s["time_step_s"], dt, 1e-9), (s["time_step_s"], dt)
    window = round(0.05 / dt) * dt
    k = 1
    while k * window < 0.05:  # the first whole window end at or after spinup_max_s
        k += 1
    assert k < 3 and s["steady_state_reached"] is False, s["steady_state_reached"]
    assert close(s["steady_state_time_s"], k * window, 1e-9), (s["steady_state_time_s"], k * window)
    assert close(T, window, 1e-9), (T, window)

    # fields.csv: the torus cells, chosen again from the samples (1 mm cells, r fastest)
    rows = list(csv.reader(open(os.path.join(out, "fields.csv"))))
    assert rows[0][2] == "samples" and rows[0][8] == "particle_collision_rate_1e-4_per_s_mm3", rows[0]
    assert rows[0][10] == "torus_cell", rows[0]
    rows = rows[1:]
    assert len(rows) == 150 * 240, len(rows)
    samples = [int(r[2]) for r in rows]
    held, wanted, torus = 0, 0.99 * sum(samples), set()
    for k in sorted(range(len(rows)), key=lambda k: (-samples[k], k)):
        if held >= wanted or samples[k] == 0:
            break
        torus.add(k)
        held += samples[k]
    assert {k for k, r in enumerate(rows) if r[10] == "1"} == torus, "torus_cell differs from the 99 % rule"
    cell_rates = [float(rows[k][8]) for k in sorted(torus)]
    assert len(cell_rates) == s["collision_rate"]["particle"]["n"]
    assert close(sum(cell_rates) / len(cell_rates), s["collision_rate"]["particle"]["mean"])
    r_p = 2.0  # mm
    under = {k % 150 for k in torus if (k // 150) * 1.0 < 2 * r_p}
    beside = {k // 150 for k in torus if (k % 150 + 1) * 1.0 > 150.0 - 2 * r_p}

    # plate_profile.csv: eq. 6 per 1 mm annulus
    rows = list(csv.reader(open(os.path.join(out, "plate_profile.csv"))))
    assert rows[0] == ["r_mm", "plate_collisions", "plate_collision_rate_1e-4_per_s_mm2", "plate_collision_force_N",
                       "under_torus"], rows[0]
    rows = rows[1:]
    assert len(rows) == 150, len(rows)
    rates, n_sum, f_sum = [], 0, 0.0
    for ir, (r_mm, n, rate, force, flag) in enumerate(rows):
        n, rate, force = int(n), float(rate), float(force)
        assert close(float(r_mm), ir + 0.5), r_mm
        expected = n / (math.pi * ((ir + 1) ** 2 - ir**2) * T * np_) / 1e-4
        assert close(rate, expected) and (n > 0 or rate == 0.0), (ir, n, rate, expected)
        assert (force > 0) == (n > 0), (ir, n, force)
        assert (flag == "1") == (ir in under), (ir, flag)
        if ir in under:
            rates.append(rate)
        n_sum += n
        f_sum += n * force
    assert n_sum == s["collisions"]["plate"] > 0, (n_sum, s["collisions"])
    assert len(rates) == s["collision_rate"]["plate"]["n"] > 0
    assert close(sum(rates) / len(rates), s["collision_rate"]["plate"]["mean"]), (rates, s["collision_rate"])
    assert close(f_sum / n_sum, s["collision_force"]["plate"]["mean"]), (f_sum / n_sum, s["collision_force"])

    # wall_profile.csv: eq. 7 as printed and per true area, per 1 mm band
    rows = list(csv.reader(open(os.path.join(out, "wall_profile.csv"))))
    assert rows[0] == ["z_mm", "wall_collisions", "wall_collision_rate_eq7_as_printed_1e-4_per_s_mm2",
                       "wall_collision_rate_per_area_1e-4_per_s_mm2", "wall_collision_force_N", "beside_torus"], rows[0]
    rows = rows[1:]
    assert len(rows) == 240, len(rows)
    rates, printed_rates, n_sum, f_sum = [], [], 0, 0.0
    for iz, (z_mm, n, printed, per_area, force, flag) in enumerate(rows):
        n, printed, per_area, force = int(n), float(printed), float(per_area), float(force)
        assert close(float(z_mm), iz + 0.5), z_mm
        expected = n / (1.0 * 150.0 * T * np_) / 1e-4
        assert close(printed, expected) and (n > 0 or printed == 0.0), (iz, n, printed, expected)
        assert close(per_area, expected / (2 * math.pi)) or per_area == expected == 0, (iz, per_area)
        assert (flag == "1") == (iz in beside), (iz, flag)
        if iz in beside:
            rates.append(per_area)
            printed_rates.append(printed)
        n_sum += n
        f_sum += n * force
    # wall collisions below the stud tops (z < 0, in the grooves' height) are in no band
    assert 0 < n_sum <= s["collisions"]["wall"], (n_sum, s["collisions"])
    assert len(rates) == s["collision_rate"]["wall"]["n"] > 0
    assert close(sum(rates) / len(rates), s["collision_rate"]["wall"]["mean"]), (rates, s["collision_rate"])
    assert close(sum(printed_rates) / len(rates), s["collision_rate"]["wall_eq7_as_printed"]["mean"])

    # config.toml: the resolved configuration, absolute paths, and it reads back to itself
    with open(os.path.join(out, "config.toml"), "rb") as f:
        written = dict(flat(tomllib.load(f)))
    resolved = config(tool, *sets, "--set", "run.out_dir=out", cwd=work)
    assert written["geometry.plate_stl"] == os.path.join(work, "plates/not_used.stl"), written["geometry.plate_stl"]
    resolved["geometry.plate_stl"] = os.path.join(work, "plates/not_used.stl")
    assert written == resolved, {k: (written.get(k), resolved.get(k)) for k in set(written) | set(resolved)
                                 if written.get(k) != resolved.get(k)}
    back = config(tool, "--config", os.path.join(out, "config.toml"), cwd="/")
    assert back == written, {k: (written.get(k), back.get(k)) for k in set(written) | set(back)
                             if written.get(k) != back.get(k)}

    # run_info.json
    info = json.load(open(os.path.join(out, "run_info.json")))
    assert set(info) == {"kernel_path", "threads", "wall_time_s", "continued_from"}, info
    assert info["kernel_path"] == "sse2" and info["threads"] == 1 and info["continued_from"] == "", info
    assert 0 < info["wall_time_s"] <= elapsed, (info, elapsed)
    print(f"outputs ok: {s['collisions']['plate']} plate and {s['collisions']['wall']} wall collisions "
          f"({n_sum} in the wall's bands), dt {s['time_step_s']:.6g} s, spin-up {k} windows, {elapsed:.1f} s")


if __name__ == "__main__":
    main()
