#!/usr/bin/env python3
"""The quarter wedge beside the whole vessel at REF (issue 19): every Tables 3-4 quantity, the torus
shape and the plate's drive from `spheronizer run` summaries, replicas of each (other seeds: other
packings), with the run-to-run scatter.

  compare.py --whole DIR... --wedge DIR... [--out FILE.md] [--csv FILE.csv] [--names A B]

--names: what the two groups are called in the table (default "whole" and "wedge"; e.g. two fills
of the whole vessel).

Each DIR holds a summary.json. For each quantity: the whole vessel's mean over its replicas, the
wedge's, their difference, the run-to-run scatter (the replicas' standard deviation pooled over
both groups) and the difference in units of the standard error of the difference of means
(pooled sd x sqrt(1/n_whole + 1/n_wedge)); "agrees" when that is at most 2. The camera's
distribution is compared by piv_compare.py."""
import json
import math
import sys

QUANTITIES = [  # (label, path in summary.json, unit)
    ("v_poloidal (Table 3)", ("velocity", "poloidal", "mean"), "m/s"),
    ("v_toroidal (Table 3)", ("velocity", "toroidal", "mean"), "m/s"),
    ("Ncf particle rate (Table 4)", ("collision_rate", "particle", "mean"), "1e-4 /(s mm^3)"),
    ("Ncp plate rate (Table 4)", ("collision_rate", "plate", "mean"), "1e-4 /(s mm^2)"),
    ("Ncw wall rate (Table 4)", ("collision_rate", "wall", "mean"), "1e-4 /(s mm^2)"),
    ("Fcf particle force (Table 4)", ("collision_force", "particle", "mean"), "N"),
    ("Fcp plate force (Table 4)", ("collision_force", "plate", "mean"), "N"),
    ("Fcw wall force (Table 4)", ("collision_force", "wall", "mean"), "N"),
    ("impact speed, plate", ("collision_impact_speed_m_per_s", "plate", "mean"), "m/s"),
    ("impact speed, pellets", ("collision_impact_speed_m_per_s", "particle", "mean"), "m/s"),
    ("fraction above breakage, plate", ("fraction_above_breakage_force", "plate"), "-"),
    ("fraction above breakage, wall", ("fraction_above_breakage_force", "wall"), "-"),
    ("torus height at the wall", ("torus_shape", "height_at_wall_mm"), "mm"),
    ("torus width at the plate", ("torus_shape", "width_at_plate_mm"), "mm"),
    ("torus area (poloidal cut)", ("torus_shape", "area_mm2"), "mm^2"),
    ("plate drive torque (whole plate)", ("plate_drive", "torque_N_m"), "N m"),
    ("plate drive power (whole plate)", ("plate_drive", "power_W"), "W"),
]


def get(j, path):
    for k in path:
        j = j[k]
    return float(j)


def main():
    args = sys.argv[1:]
    groups = {"--whole": [], "--wedge": []}
    out_md = out_csv = None
    names = []
    key = None
    for a in args:
        if a in groups:
            key = a
        elif a in ("--out", "--csv", "--names"):
            key = a
        elif key == "--names":
            names.append(a)
            key = "--names" if len(names) < 2 else None
        elif key == "--out":
            out_md, key = a, None
        elif key == "--csv":
            out_csv, key = a, None
        elif key in groups:
            groups[key].append(a)
        else:
            sys.exit(__doc__)
    if names and len(names) != 2:
        sys.exit("compare.py: --names takes two names")
    na, nb = names or ["whole", "wedge"]
    whole = [json.load(open(d + "/summary.json")) for d in groups["--whole"]]
    wedge = [json.load(open(d + "/summary.json")) for d in groups["--wedge"]]
    if len(whole) < 2 or len(wedge) < 2:
        sys.exit("compare.py: at least two replicas of each (--whole DIR DIR --wedge DIR DIR)")
    rows = []
    for label, path, unit in QUANTITIES:
        a = [get(j, path) for j in whole]
        b = [get(j, path) for j in wedge]
        ma, mb = sum(a) / len(a), sum(b) / len(b)
        ss = sum((x - ma) ** 2 for x in a) + sum((x - mb) ** 2 for x in b)
        sd = math.sqrt(ss / (len(a) + len(b) - 2))
        se = sd * math.sqrt(1 / len(a) + 1 / len(b))
        z = (mb - ma) / se if se > 0 else (0.0 if mb == ma else math.inf)
        rows.append((label, unit, a, b, ma, mb, sd, z))
    lines = [f"{na}: {len(whole)} runs ({whole[0]['particles']} pellets); {nb}: {len(wedge)} runs "
             f"({wedge[0]['particles']} pellets). Scatter: the replicas' standard deviation pooled over both groups; "
             f"z: the difference over its standard error (pooled sd x sqrt(1/n_{na} + 1/n_{nb})).", "",
             f"| quantity | unit | {na} (runs) | {nb} (runs) | {na} mean | {nb} mean | difference | scatter (sd) | z | agrees (abs z <= 2) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    fmt = lambda v: f"{v:.4g}"
    for label, unit, a, b, ma, mb, sd, z in rows:
        rel = f" ({100 * (mb - ma) / ma:+.1f} %)" if ma != 0 else ""
        lines.append(f"| {label} | {unit} | {', '.join(map(fmt, a))} | {', '.join(map(fmt, b))} | {fmt(ma)} | {fmt(mb)} | "
                     f"{fmt(mb - ma)}{rel} | {fmt(sd)} | {z:+.2f} | {'yes' if abs(z) <= 2 else 'NO'} |")
    agree = sum(1 for r in rows if abs(r[7]) <= 2)
    lines += ["", f"{agree} of {len(rows)} quantities agree within 2 standard errors of the run-to-run scatter.",
              f"Wall time (2 threads): {na} " + ", ".join(f"{j['wall_time_s']:.0f} s" for j in whole) +
              f"; {nb} " + ", ".join(f"{j['wall_time_s']:.0f} s" for j in wedge) + "."]
    text = "\n".join(lines) + "\n"
    print(text)
    if out_md:
        open(out_md, "w").write(text)
    if out_csv:
        with open(out_csv, "w") as f:
            f.write(f"quantity,unit,{na}_mean,{nb}_mean,difference,scatter_sd,z\n")
            for label, unit, a, b, ma, mb, sd, z in rows:
                f.write(f"{label},{unit},{ma!r},{mb!r},{mb - ma!r},{sd!r},{z!r}\n")


if __name__ == "__main__":
    main()
