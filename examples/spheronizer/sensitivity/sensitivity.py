#!/usr/bin/env python3
"""The sensitivity table of issue 17 from run_sensitivity.sh's output folder.

For every unknown the seed leaves open, at two values: the Tables 3-4 means and the torus's shape
(summary.json: height at the wall H, width at the plate W, torus area A), their change against the
case's reference (the baseline branch for the branches, packing 1 for the cases filled anew), that
change in units of the three REF packings' scatter (their standard deviation), and its direction
by the sweep's rule (directions.hpp: "same" below 5 % of the reference or within 2 combined block
standard errors, else up or down; the area without standard errors: the 5 % rule alone).
Writes sensitivity.csv and sensitivity.md into the folder.
usage: sensitivity.py OUT_DIR
"""
import csv
import json
import math
import os
import statistics
import sys

RUNS = [  # name, what, reference
    ("damping_low", "viscous damping zeta 0 -> 0.05", "baseline"),
    ("damping_high", "viscous damping zeta 0 -> 0.2", "baseline"),
    ("wall_stiffness_half", "pellet-wall ST 0.8 -> 0.4 N/mm", "baseline"),
    ("wall_stiffness_double", "pellet-wall ST 0.8 -> 1.6 N/mm", "baseline"),
    ("stud_small", "stud 3 -> 2 mm", "packing1"),
    ("stud_large", "stud 3 -> 4 mm", "packing1"),
    ("groove_narrow", "groove width 2 -> 1.5 mm", "packing1"),
    ("groove_wide", "groove width 2 -> 3 mm", "packing1"),
    ("groove_shallow", "groove depth 1.5 -> 1 mm", "packing1"),
    ("groove_deep", "groove depth 1.5 -> 2 mm", "packing1"),
    ("density_low", "pellet density 1500 -> 1200 kg/m3", "packing1"),
    ("density_high", "pellet density 1500 -> 1800 kg/m3", "packing1"),
]
QUANTITIES = ["v_poloidal", "v_toroidal", "Ncp", "Ncf", "Ncw", "Fcp", "Fcf", "Fcw", "H", "W", "A"]


def load(out, name):
    path = os.path.join(out, name, "summary.json")
    if not os.path.exists(path):
        return None
    s = json.load(open(path))
    se = s["standard_error"]
    shape = s["torus_shape"]
    v = {"v_poloidal": (s["velocity"]["poloidal"]["mean"], se["v_poloidal"]),
         "v_toroidal": (s["velocity"]["toroidal"]["mean"], se["v_toroidal"]),
         "Ncp": (s["collision_rate"]["particle"]["mean"], se["Ncp"]),
         "Ncf": (s["collision_rate"]["plate"]["mean"], se["Ncf"]),
         "Ncw": (s["collision_rate"]["wall"]["mean"], se["Ncw"]),
         "Fcp": (s["collision_force"]["particle"]["mean"], se["Fcp"]),
         "Fcf": (s["collision_force"]["plate"]["mean"], se["Fcf"]),
         "Fcw": (s["collision_force"]["wall"]["mean"], se["Fcw"]),
         "H": (shape["height_at_wall_mm"], shape["height_at_wall_se_mm"]),
         "W": (shape["width_at_plate_mm"], shape["width_at_plate_se_mm"]),
         "A": (shape["area_mm2"], -1.0)}
    return v


def direction(ref, value, se_ref, se_value):
    change = value - ref
    if abs(change) < 0.05 * abs(ref):
        return "same"
    if se_ref >= 0 and se_value >= 0 and abs(change) <= 2 * math.hypot(se_ref, se_value):
        return "same"
    return "up" if change > 0 else "down"


def main(out):
    runs = {name: load(out, name) for name in ["packing1", "packing2", "packing3", "baseline"] + [r[0] for r in RUNS]}
    packings = [runs[p] for p in ("packing1", "packing2", "packing3") if runs[p]]
    scatter = {q: statistics.stdev([p[q][0] for p in packings]) if len(packings) >= 2 else float("nan")
               for q in QUANTITIES}
    rows = []
    for name, what, ref_name in RUNS:
        r, ref = runs[name], runs[ref_name]
        if not r or not ref:
            continue
        for q in QUANTITIES:
            (a, sa), (b, sb) = ref[q], r[q]
            rows.append({"run": name, "change": what, "quantity": q, "reference": ref_name, "ref_value": a,
                         "value": b, "relative_change": (b - a) / a if a else float("nan"),
                         "change_in_packing_scatters": (b - a) / scatter[q] if scatter[q] > 0 else float("nan"),
                         "direction": direction(a, b, sa, sb)})
    with open(os.path.join(out, "sensitivity.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else ["run"])
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(out, "sensitivity.md"), "w") as f:
        f.write("| change | " + " | ".join(QUANTITIES) + " |\n|---|" + "---|" * len(QUANTITIES) + "\n")
        f.write("| packing scatter (sd of 3) | " + " | ".join(f"{scatter[q]:.3g}" for q in QUANTITIES) + " |\n")
        for name, what, _ in RUNS:
            cells = {row["quantity"]: row for row in rows if row["run"] == name}
            if not cells:
                continue
            f.write(f"| {what} | " + " | ".join(
                f"{100 * cells[q]['relative_change']:+.1f} % {cells[q]['direction']}" for q in QUANTITIES) + " |\n")
    print(f"sensitivity: {len(rows)} rows from {sum(1 for n, _, _ in RUNS if runs[n])} runs, "
          f"{len(packings)} packings; written to {out}/sensitivity.csv and .md")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
