#!/usr/bin/python3
"""Draws fig_pellet_<name>.png per record from the curves/ folder that `spheronizer calibrate
compression` writes: the measured curve, the fitted Walton-Braun curve along the measured path,
the simulated test (one DEM sphere between platens) and, below, the residuals."""
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def column(rows, header, name):
    k = header.index(name)
    return [float(r[k]) if r[k] != "" else float("nan") for r in rows]


def main(out_dir):
    for measured in sorted(glob.glob(os.path.join(out_dir, "curves", "*_measured.csv"))):
        name = os.path.basename(measured)[: -len("_measured.csv")]
        with open(measured) as f:
            rows = list(csv.reader(f))
        header, rows = rows[0], rows[1:]
        d = column(rows, header, "displacement_from_toe_mm")
        fig, (ax, res) = plt.subplots(2, 1, figsize=(6.5, 6), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
        ax.plot(d, column(rows, header, "force_N"), color="0.6", lw=0.8, label="measured")
        ax.plot(d, column(rows, header, "fitted_force_N"), color="tab:blue", lw=1.4, label="fit (Walton-Braun, K1, K2)")
        simulated = os.path.join(out_dir, "curves", name + "_simulated.csv")
        if os.path.exists(simulated):
            with open(simulated) as f:
                srows = list(csv.reader(f))
            ax.plot(column(srows[1:], srows[0], "displacement_from_toe_mm"), column(srows[1:], srows[0], "force_N"),
                    color="tab:red", lw=1.0, ls="--", label="DEM test (sphere between platens)")
            res.plot(d, column(rows, header, "sim_residual_N"), color="tab:red", lw=0.6, label="measured - DEM")
        res.plot(d, column(rows, header, "fit_residual_N"), color="tab:blue", lw=0.6, alpha=0.7, label="measured - fit")
        ax.set_ylabel("force [N]")
        ax.set_title(name, fontsize=10)
        ax.legend(fontsize=8)
        res.set_xlabel("platen travel from the toe [mm]")
        res.set_ylabel("residual [N]")
        res.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "fig_pellet_%s.png" % name), dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1])
