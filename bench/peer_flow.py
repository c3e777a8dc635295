#!/usr/bin/python3
"""The same-flow comparison's data handling (numpy):
  peer_flow.py make-data SETTLED.dump SEED OUT.data   a LIGGGHTS read_data file of the settled
                                                     state, every coordinate moved by U(-1e-9, 1e-9) m
  peer_flow.py reduce FRAMES.dump PLATE OUT.json     statistics of one copy (z = 0 at the stud tops)
  peer_flow.py compare OUT.json RUN.json...          both engines' copies: means, scatter, differences
Statistics over the frames: mean toroidal and poloidal speed, mean height, height quantiles
(10/50/90 %) at the wall (centres within 8 mm of it), particles seen in a wall sector (the PIV
camera's first layer: surface within 2 mm of the wall, |theta| < 15 deg, 0 < z < 60 mm), and the
occupancy of the poloidal cut (2 mm cells), compared by correlation."""
import json
import os
import sys

import numpy as np

R, RP, DEPTH = 0.150, 0.002, 0.0015


def frames(path):
    with open(path) as f:
        lines = f.read().split("\n")
    i, out = 0, []
    while i < len(lines):
        if not lines[i].startswith("ITEM: TIMESTEP"):
            i += 1
            continue
        n = int(lines[i + 3])
        cols = lines[i + 8].split()[2:]
        data = np.array([[float(x) for x in l.split()] for l in lines[i + 9:i + 9 + n]])
        out.append({c: data[:, k] for k, c in enumerate(cols)})
        i += 9 + n
    return out


def make_data(dump, seed, out):
    f = frames(dump)[-1]
    rng = np.random.default_rng(int(seed))
    n = len(f["id"])
    x, y, z = (f[c] + rng.uniform(-1e-9, 1e-9, n) for c in ("x", "y", "z"))
    with open(out, "w") as o:
        o.write("LIGGGHTS data file: settled state + U(-1e-9, 1e-9) m, seed %s\n\n%d atoms\n2 atom types\n" % (seed, n))
        o.write("-0.16 0.16 xlo xhi\n-0.16 0.16 ylo yhi\n-0.005 0.25 zlo zhi\n\nAtoms\n\n")
        for k in range(n):
            o.write("%d 1 %.17g 1500 %.17g %.17g %.17g\n" % (f["id"][k], 2 * f["radius"][k], x[k], y[k], z[k]))
        o.write("\nVelocities\n\n")
        for k in range(n):
            o.write("%d %.17g %.17g %.17g %.17g %.17g %.17g\n" % (f["id"][k], f["vx"][k], f["vy"][k], f["vz"][k],
                                                                 f["omegax"][k], f["omegay"][k], f["omegaz"][k]))


def reduce(dump, plate, out):
    fr = frames(dump)
    dz = DEPTH if plate == "hatched" else 0.0  # the deck's z = 0 is the groove floor of the hatched plate
    vt, vp, zs, zw, seen = [], [], [], [], []
    edges_r, edges_z = np.arange(0.0, R + 1e-9, 0.002), np.arange(-0.002, 0.120 + 1e-9, 0.002)
    occ = np.zeros((len(edges_r) - 1, len(edges_z) - 1))
    for f in fr:
        x, y, z = f["x"], f["y"], f["z"] - dz
        r = np.hypot(x, y)
        c, s = x / r, y / r
        v_t = c * f["vy"] - s * f["vx"]
        v_r = c * f["vx"] + s * f["vy"]
        vt.append(v_t.mean())
        vp.append(np.hypot(v_r, f["vz"]).mean())
        zs.append(z.mean())
        zw.append(z[r > R - 0.008])
        th = np.arctan2(y, x)
        seen.append(int(np.sum((R - (r + f["radius"]) < 0.002) & (np.abs(th) < np.radians(15)) & (z > 0) & (z < 0.060))))
        h, _, _ = np.histogram2d(r, z, bins=(edges_r, edges_z))
        occ += h
    zw = np.concatenate(zw)
    q = (lambda p: 1e3 * float(np.quantile(zw, p))) if zw.size else (lambda p: float("nan"))
    res = {"frames": len(fr), "v_toroidal": float(np.mean(vt)), "v_poloidal": float(np.mean(vp)),
           "z_mean_mm": 1e3 * float(np.mean(zs)),
           "z_wall_q10_mm": q(0.1), "z_wall_q50_mm": q(0.5), "z_wall_q90_mm": q(0.9), "seen_in_sector": float(np.mean(seen)),
           "occupancy": (occ / occ.sum()).tolist()}
    json.dump(res, open(out, "w"))


def compare(out, runs):
    data = [(json.load(open(p)), p) for p in runs]
    engines = {}
    for d, p in data:
        # by the file's name: flow/liggghts*_... or flow/ours*_... (ours-stl-liggghts_...: ours)
        engines.setdefault("liggghts" if os.path.basename(p).startswith("liggghts") else "ours", []).append(d)
    keys = ["v_toroidal", "v_poloidal", "z_mean_mm", "z_wall_q10_mm", "z_wall_q50_mm", "z_wall_q90_mm",
            "seen_in_sector"]
    table = {}
    for k in keys:
        row = {}
        for e, ds in engines.items():
            v = np.array([d[k] for d in ds])
            row[e] = {"mean": float(v.mean()), "std": float(v.std(ddof=1)) if len(v) > 1 else 0.0, "copies": len(v)}
        if len(engines) == 2:
            a, b = row["ours"], row["liggghts"]
            se = np.sqrt(a["std"] ** 2 / a["copies"] + b["std"] ** 2 / b["copies"])
            row["difference"] = a["mean"] - b["mean"]
            row["difference_in_standard_errors"] = float(row["difference"] / se) if se > 0 else None
        table[k] = row
    maps = {e: np.mean([np.array(d["occupancy"]) for d in ds], axis=0) for e, ds in engines.items()}
    corr = {}
    for e, ds in engines.items():  # within an engine, copy against copy: the scatter of the correlation
        cs = [np.corrcoef(np.ravel(ds[i]["occupancy"]), np.ravel(ds[j]["occupancy"]))[0, 1]
              for i in range(len(ds)) for j in range(i + 1, len(ds))]
        corr["within_" + e] = float(np.mean(cs)) if cs else None
    if len(maps) == 2:
        corr["between_engines"] = float(np.corrcoef(np.ravel(maps["ours"]), np.ravel(maps["liggghts"]))[0, 1])
    result = {"statistics": table, "occupancy_correlation": corr}
    json.dump(result, open(out, "w"), indent=1)
    print("%-16s %22s %22s %12s" % ("quantity", "ours (mean +- std)", "LIGGGHTS (mean +- std)", "diff / SE"))
    for k, row in table.items():
        o, l = row.get("ours", {}), row.get("liggghts", {})
        print("%-16s %12.4f +- %-7.4f %12.4f +- %-7.4f %12s" % (k, o.get("mean", 0), o.get("std", 0), l.get("mean", 0),
              l.get("std", 0), "%.1f" % row["difference_in_standard_errors"] if row.get("difference_in_standard_errors") is not None else "-"))
    print("occupancy correlation:", corr)


if __name__ == "__main__":
    cmd = sys.argv[1]
    if cmd == "make-data":
        make_data(*sys.argv[2:5])
    elif cmd == "reduce":
        reduce(*sys.argv[2:5])
    elif cmd == "compare":
        compare(sys.argv[2], sys.argv[3:])
