#!/usr/bin/python3
"""Draws fig_piv.png (like the seed's Fig. 12) from the piv_distribution.csv and piv_summary.json
that `spheronizer piv` writes: the observed speed distribution per delta_r (histogram as steps,
smooth density as a line, modes marked), and the measured distribution when one was given."""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out_dir):
    with open(out_dir + "/piv_distribution.csv") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:] if r]
    with open(out_dir + "/piv_summary.json") as f:
        summary = json.load(f)
    speed = [r[0] for r in data]
    fig, (ax, lg) = plt.subplots(2, 1, figsize=(7, 7), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
    for k, curve in enumerate(summary["curves"]):
        name = "dr%gmm" % curve["delta_r_mm"]
        c = colours[k % len(colours)]
        hist = [r[header.index("histogram_" + name)] for r in data]
        smooth = [r[header.index("density_" + name)] for r in data]
        ax.step(speed, hist, where="mid", color=c, alpha=0.3, lw=0.8)
        ax.plot(speed, smooth, color=c, lw=1.8,
                label="DEM, Δr = %g mm (%d samples)" % (curve["delta_r_mm"], curve["samples"]))
        lg.semilogy(speed, [max(x, 1e-6) for x in smooth], color=c, lw=1.4)
        for m in curve["modes_m_s"]:
            ax.axvline(m, color=c, ls=":", lw=0.8)
    if "measured" in header:
        meas = [r[header.index("measured")] for r in data]
        ax.plot(speed, meas, color="black", lw=2, ls="--", label="measured (%s)" % summary["measured"]["file"].split("/")[-1])
        lg.semilogy(speed, [max(x, 1e-6) for x in meas], color="black", lw=1.6, ls="--")
        for m in summary["measured"]["modes_m_s"]:
            ax.axvline(m, color="black", ls=":", lw=0.8)
    lg.set_xlabel("observed velocity |(v_θ, v_z)| [m/s]")
    lg.set_ylabel("density, log [s/m]")
    lg.set_ylim(1e-4, None)
    ax.set_ylabel("probability density [s/m]")
    ax.set_title("Wall camera, %s mode, sector %s°, z ≤ %g mm (first layer above %g mm)"
                 % (summary["mode"], summary["sector_deg"], summary["z_max_mm"], summary["z_split_mm"]), fontsize=9)
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_dir + "/fig_piv.png", dpi=120)


if __name__ == "__main__":
    main(sys.argv[1])
