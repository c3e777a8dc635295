#!/usr/bin/env python3
"""examples/calibration/README.md's figures, on its own data set (examples/calibration/data, 12
records, truth.csv what they were drawn from):

- "Recovered against the generator's truth, worst of the 12 records: K1 0.05 %, K2 0.78 %, e 0.42 %,
  breakage force 0.32 %, strength 0.36 %, toe 0.06 um, none flagged toe only";
- its Table 1 ("ours (12 records)": strength 0.122 +- 0.058 MPa, breakage force 0.292 +- 0.064 N,
  CoR 0.3108 +- 0.0097, stiffness 0.744 +- 0.232 N/mm);
- "The simulated test follows the fitted curve within 0.101 % of the peak force on every record":
  simulated here on the record with the largest deviation, pellet_002 (the others lie at
  0.016-0.063 %; all 12 take about 30 s), with its RMS residual against the record between the
  0.5 mN noise and 0.8 mN.

Each bound is the README's figure plus half a unit of its last printed digit (the rounding of the
figure), e.g. K2 0.80 % -> 0.805 %. The fit is deterministic on fixed files: a change of the fit
that moves a worst case beyond the README's figure fails here (and the README must change with it).

usage: check_example_set.py SPHERONIZER EXAMPLES_CALIBRATION_DIR WORKDIR"""
import csv
import glob
import os
import shutil
import subprocess
import sys


def run(tool, files, out, *extra):
    if os.path.exists(out):
        shutil.rmtree(out)
    p = subprocess.run([tool, "calibrate", "compression", *files, "--out", out, "--no-figures", *extra],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return list(csv.DictReader(open(os.path.join(out, "pellets.csv"))))


def main():
    tool, example, work = sys.argv[1], sys.argv[2], sys.argv[3]
    files = sorted(glob.glob(os.path.join(example, "data", "pellet_*.*")))
    assert len(files) == 12, files
    truth = {r["file"]: r for r in csv.DictReader(open(os.path.join(example, "data", "truth.csv")))}
    rows = run(tool, files, os.path.join(work, "fit"), "--no-simulation")
    worst = {}
    for p in rows:
        t = truth[os.path.basename(p["file"])]
        for what, a, b in (("K1", "K1_N_per_mm", "K1_N_per_mm"), ("K2", "K2_N_per_mm", "K2_N_per_mm"),
                           ("e", "e", "e_stiffness"), ("breakage force", "breakage_force_N", "breakage_force_N"),
                           ("strength", "strength_MPa", "strength_MPa")):
            worst[what] = max(worst.get(what, 0.0), 100 * abs(float(p[b]) / float(t[a]) - 1))
        # the toe: where the K1 line meets F = 0, after the generator's 20 um approach
        worst["toe um"] = max(worst.get("toe um", 0.0), 1e3 * abs(float(p["toe_mm"]) - float(t["toe_mm"]) - 0.020))
        assert p["k1_fit"] == "toe+line", p["file"]
    readme = {"K1": 0.05, "K2": 0.78, "e": 0.42, "breakage force": 0.32, "strength": 0.36, "toe um": 0.06}
    for what, figure in readme.items():  # every figure printed to 0.01 (% or um)
        assert worst[what] <= figure + 0.005, f"{what}: worst {worst[what]:.4f}, README {figure}"
    table = {r["parameter"]: r for r in csv.DictReader(
        line for line in open(os.path.join(work, "fit", "table1.csv")) if not line.startswith("#"))}
    for name, mean, std, half in (("compression_strength", 0.122, 0.058, 5e-4), ("breakage_force", 0.292, 0.064, 5e-4),
                                  ("equivalent_coefficient_of_restitution", 0.3108, 0.0097, 5e-5),
                                  ("stiffness", 0.744, 0.232, 5e-4)):
        assert abs(float(table[name]["mean"]) - mean) <= half and abs(float(table[name]["std"]) - std) <= half, \
            (name, table[name], mean, std)
    sim = run(tool, [f for f in files if f.endswith("pellet_002.txt")], os.path.join(work, "sim"))
    dev, rms = float(sim[0]["sim_max_dev_from_fit_rel"]), float(sim[0]["sim_rms_residual_N"])
    assert dev <= 0.00101, f"simulated test: {100 * dev:.4f} % of the peak force from the fit (README 0.101 %)"
    assert 0.5e-3 <= rms <= 0.8e-3, rms
    print("worst of 12: " + ", ".join(f"{k} {v:.4f}" for k, v in worst.items()) +
          f"; pellet_002 simulated within {100 * dev:.4f} % of the fit, RMS {1e3 * rms:.3f} mN")


if __name__ == "__main__":
    main()
