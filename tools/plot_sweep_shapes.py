#!/usr/bin/python3
"""The torus of every case of a sweep on one sheet: the residence probability in the poloidal cut
(each case's fields.csv, one colour scale for all), the height at the wall and the width at the
plate of torus_shapes.csv marked on each, REF first and each +/- pair side by side.

usage: /usr/bin/python3 tools/plot_sweep_shapes.py SWEEP_DIR   (writes SWEEP_DIR/fig_torus_shapes.png)
Exit code 3 if matplotlib or numpy cannot be imported (Debian: python3-matplotlib, python3-numpy)."""
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:
    print(f"plot_sweep_shapes.py: {e}", file=sys.stderr)
    sys.exit(3)

ORDER = ["REF", "ROT+", "ROT-", "LOAD+", "LOAD-", "PS+", "PS-", "CoR+", "CoR-", "ST+", "ST-", "CoF+", "CoF-"]


def residence(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    r = np.array([float(x["r_mm"]) for x in rows])
    z = np.array([float(x["z_mm"]) for x in rows])
    rho = np.array([float(x["residence_per_m3"]) for x in rows])
    rs, zs = np.unique(r), np.unique(z)
    return rs, zs, rho.reshape(len(zs), len(rs))


def main(out):
    shapes = {}
    if os.path.exists(f"{out}/torus_shapes.csv"):
        with open(f"{out}/torus_shapes.csv") as f:
            for row in csv.DictReader(f):
                shapes[row["case"]] = row
    cases = [c for c in ORDER if os.path.exists(f"{out}/{c}/fields.csv")]
    if not cases:
        print(f"plot_sweep_shapes.py: no case with a fields.csv in {out}", file=sys.stderr)
        return 1
    maps = {c: residence(f"{out}/{c}/fields.csv") for c in cases}
    vmax = max([np.percentile(m[2][m[2] > 0], 99) for m in maps.values() if (m[2] > 0).any()] or [1.0])
    ncol = 2
    nrow = 1 + (len(ORDER) - 1 + 1) // ncol  # REF alone on the first row, each +/- pair on a row
    fig, axes = plt.subplots(nrow, ncol, figsize=(10, 2.6 * nrow), squeeze=False)
    slots = [(0, 0)] + [(1 + k // 2, k % 2) for k in range(len(ORDER) - 1)]
    used = set()
    for c in cases:
        i, j = slots[ORDER.index(c)]
        used.add((i, j))
        ax = axes[i, j]
        rs, zs, rho = maps[c]
        mesh = ax.pcolormesh(rs, zs, rho, vmin=0, vmax=vmax, cmap="viridis", shading="nearest")
        r_wall = rs.max() + 0.5 * (rs[1] - rs[0])
        title = c
        if c in shapes:
            h, w = float(shapes[c]["height_at_wall_mm"]), float(shapes[c]["width_at_plate_mm"])
            ax.axhline(h, color="white", lw=0.8, ls="--")
            ax.axvline(r_wall - w, color="white", lw=0.8, ls=":")
            title += f": H {h:.1f} mm, W {w:.1f} mm, area {float(shapes[c]['torus_area_mm2']):.0f} mm²"
        ax.set_xlim(r_wall - 60, r_wall)
        ax.set_ylim(0, 70)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("r / mm", fontsize=8)
        ax.set_ylabel("z / mm", fontsize=8)
    for i in range(nrow):
        for j in range(ncol):
            if (i, j) not in used:
                axes[i, j].axis("off")
    fig.colorbar(mesh, ax=axes.ravel().tolist(), shrink=0.6, label="residence probability density / m^-3")
    fig.suptitle("torus per case (dashed: height at the wall H, dotted: width at the plate W, 95 % of the "
                 "centres)", fontsize=10)
    fig.savefig(f"{out}/fig_torus_shapes.png", dpi=110)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
