#!/usr/bin/env python3
"""fig_located.png of a diagnosis folder: recording against model per observable and height band,
the bands that differ shaded; the speed distributions beside each other. Exit 3 without matplotlib."""
import csv
import json
import math
import os
import re
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(3)


def band_range(label):
    """(low, high) [mm] of a band label "z 5-10 mm" (either bound may be negative)."""
    m = re.match(r"z (-?[0-9.]+)-(-?[0-9.]+) mm", label)
    return float(m.group(1)), float(m.group(2))


def speed_axes(ax, v, dens):
    """The speed panel's axes, to 1.2 times the speed below which 99.5 % of the recording's lie."""
    total, run, vmax = sum(dens), 0.0, v[-1] if v else 1.0
    for vi, di in zip(v, dens):
        run += di
        if total > 0 and run >= 0.995 * total:
            vmax = vi
            break
    ax.set_xlim(0, 1.2 * vmax)
    ax.set_xlabel("speed seen [m/s]")
    ax.set_ylabel("density [s/m]")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)


def main(d):
    rows = list(csv.DictReader(open(os.path.join(d, "located.csv"))))
    banded = ["seen_per_frame", "mean_u_theta", "sd_u_theta", "mean_u_z", "sd_u_z"]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
    for ax, name in zip(axes.flat, banded):
        sel = [r for r in rows if r["observable"] == name and r["band"] != "all"]
        z = [0.5 * sum(band_range(r["band"])) for r in sel]
        f = lambda k: [float(r[k]) if r[k] != "nan" else math.nan for r in sel]
        rec, rsd, mod, msd = f("recording"), f("recording_sd"), f("model"), f("model_sd")
        ax.errorbar(rec, z, xerr=rsd, fmt="o-", color="k", ms=3, label="recording")
        ax.errorbar(mod, z, xerr=msd, fmt="s--", color="tab:red", ms=3, label="model")
        for r, zc in zip(sel, z):
            if r["differs"] == "1":
                lo, hi = band_range(r["band"])
                ax.axhspan(lo, hi, color="gold", alpha=0.35, lw=0)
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
    speed_axes(ax, v, [float(r["recording"]) for r in sd])
    fig.suptitle("recording vs model per height band (shaded: differs beyond the threshold)")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig_located.png"), dpi=110)


def before_after(d):
    """fig_before_after.png: on the frames the fit did not use, the recording against the baseline
    and the fitted model per band, and the speed distributions."""
    path = os.path.join(d, "before_after.csv")
    if not os.path.exists(path):
        return
    rows = list(csv.DictReader(open(path)))
    if not any(r["fitted"] for r in rows):
        return
    banded = ["seen_per_frame", "mean_u_theta", "sd_u_theta", "mean_u_z", "sd_u_z"]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
    val = lambda r, k: float(r[k]) if r[k] not in ("", "nan", "null") else math.nan
    for ax, name in zip(axes.flat, banded):
        sel = [r for r in rows if r["observable"] == name and r["band"] != "all"]
        z = [0.5 * sum(band_range(r["band"])) for r in sel]
        ax.errorbar([val(r, "recording_check") for r in sel], z, xerr=[val(r, "recording_check_sd") for r in sel],
                    fmt="o-", color="k", ms=3, label="recording (unused frames)")
        ax.plot([val(r, "baseline") for r in sel], z, "s--", color="tab:red", ms=3, label="baseline")
        ax.plot([val(r, "fitted") for r in sel], z, "^-", color="tab:blue", ms=3, label="fitted")
        ax.set_xlabel(f"{name} [{sel[0]['unit'] if sel else ''}]")
        ax.set_ylabel("z [mm]")
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=8)
    ax = axes.flat[5]
    sd = list(csv.DictReader(open(os.path.join(d, "speed_distribution.csv"))))
    v = [float(r["speed_m_s"]) for r in sd]
    dens = [float(r["recording"]) for r in sd]
    ax.plot(v, dens, "k-", label="recording")
    ax.plot(v, [float(r["model_1"]) for r in sd], "--", color="tab:red", label="baseline (packing 1)")
    if "fitted" in sd[0]:
        ax.plot(v, [float(r["fitted"]) for r in sd], "-", color="tab:blue", label="fitted")
    speed_axes(ax, v, dens)
    j = json.load(open(os.path.join(d, "diagnosis.json")))
    fit = j.get("fit") or {}
    title = ", ".join(f"{e} = {v:.4g}" for e, v in zip(fit.get("effects", []), fit.get("values", [])))
    fig.suptitle(f"before and after the fit ({title}); misfit on unused frames "
                 f"{fit.get('misfit_before_unused_frames', float('nan')):.3g} -> {fit.get('misfit_after_unused_frames', float('nan')):.3g}")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig_before_after.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
    before_after(sys.argv[1])
