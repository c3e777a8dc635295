#!/usr/bin/env python3
"""fig_located.png of a diagnosis folder: recording against model per observable and height band,
the bands that differ shaded; the speed distributions beside each other. Exit 3 without matplotlib."""
import csv
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(3)


def main(d):
    rows = list(csv.DictReader(open(os.path.join(d, "located.csv"))))
    banded = ["seen_per_frame", "mean_u_theta", "sd_u_theta", "mean_u_z", "sd_u_z"]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
    for ax, name in zip(axes.flat, banded):
        sel = [r for r in rows if r["observable"] == name and r["band"] != "all"]
        z = []
        for r in sel:
            lo, hi = r["band"].split()[1].split("-")
            z.append(0.5 * (float(lo) + float(hi)))
        f = lambda k: [float(r[k]) if r[k] != "nan" else math.nan for r in sel]
        rec, rsd, mod, msd = f("recording"), f("recording_sd"), f("model"), f("model_sd")
        ax.errorbar(rec, z, xerr=rsd, fmt="o-", color="k", ms=3, label="recording")
        ax.errorbar(mod, z, xerr=msd, fmt="s--", color="tab:red", ms=3, label="model")
        for r, zc in zip(sel, z):
            if r["differs"] == "1":
                lo, hi = r["band"].split()[1].split("-")
                ax.axhspan(float(lo), float(hi), color="gold", alpha=0.35, lw=0)
        unit = sel[0]["unit"] if sel else ""
        ax.set_xlabel(f"{name} [{unit}]")
        ax.set_ylabel("z [mm]")
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=8)
    ax = axes.flat[5]
    sd = list(csv.DictReader(open(os.path.join(d, "speed_distribution.csv"))))
    v = [float(r["speed_m_s"]) for r in sd]
    ax.plot(v, [float(r["recording"]) for r in sd], "k-", label="recording")
    for k in [c for c in sd[0].keys() if c.startswith("model_")]:
        ax.plot(v, [float(r[k]) for r in sd], "--", color="tab:red", lw=0.8, label=k if k == "model_1" else None)
    dens = [float(r["recording"]) for r in sd]
    total, run, vmax = sum(dens), 0.0, v[-1] if v else 1.0
    for vi, di in zip(v, dens):  # the axis to where 99.5 % of the recording's speeds lie
        run += di
        if total > 0 and run >= 0.995 * total:
            vmax = vi
            break
    ax.set_xlim(0, 1.2 * vmax)
    ax.set_xlabel("speed seen [m/s]")
    ax.set_ylabel("density [s/m]")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.suptitle("recording vs model per height band (shaded: differs beyond the threshold)")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig_located.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
