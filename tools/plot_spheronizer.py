#!/usr/bin/python3
"""Figures of a spheronizer run, like the seed's Figs 4-10, from its CSV outputs.

usage: /usr/bin/python3 tools/plot_spheronizer.py OUT_DIR

Writes into OUT_DIR:
  fig_velocity.png   poloidal velocity vectors over the toroidal speed (Figs 4-5)
  fig_residence.png  residence probability density in the poloidal cut (Fig 6)
  fig_particle_collisions.png  interparticle collision rate and mean force per cell (Figs 7, 9)
  fig_geometry_collisions.png  plate and wall collision rates and forces (Figs 8, 10)
Axes in mm (r from the axis, z from the stud tops).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def grid(d, key):
    r, z = np.unique(d["r_mm"]), np.unique(d["z_mm"])
    g = np.full((len(z), len(r)), np.nan)
    ir = np.searchsorted(r, d["r_mm"])
    iz = np.searchsorted(z, d["z_mm"])
    g[iz, ir] = d[key]
    return r, z, g


def occupied_extent(d):
    """The box holding 99.5 % of the particle samples (the torus, not the few flying high)."""
    w = d["samples"]
    if w.sum() == 0:
        return 0, d["r_mm"].max(), 0, d["z_mm"].max()

    def quantile(x, q):
        order = np.argsort(x)
        c = np.cumsum(w[order]) / w.sum()
        return x[order][min(np.searchsorted(c, q), len(x) - 1)]

    return (max(quantile(d["r_mm"], 0.0025) - 5, 0), d["r_mm"].max() + 1, 0, quantile(d["z_mm"], 0.995) + 5)


def cut_map(ax, d, key, label, mask, log=False):
    r, z, g = grid(d, key)
    _, _, m = grid(d, "samples")
    g = np.where(mask(m, g), g, np.nan)
    if log:
        g = np.where(g > 0, g, np.nan)
        im = ax.pcolormesh(r, z, g, shading="nearest", norm=matplotlib.colors.LogNorm())
    else:
        im = ax.pcolormesh(r, z, g, shading="nearest")
    ax.set_xlabel("r / mm")
    ax.set_ylabel("z / mm")
    ax.set_aspect("equal", adjustable="box")
    plt.colorbar(im, ax=ax, label=label)
    return r, z


def main(out):
    d = read(f"{out}/fields.csv")
    x0, x1, y0, y1 = occupied_extent(d)
    occupied = lambda m, g: m > 0  # noqa: E731

    fig, ax = plt.subplots(figsize=(7, 6))
    cut_map(ax, d, "v_theta_m_per_s", "toroidal speed v_theta / (m/s)", occupied)
    r, z, vr = grid(d, "v_r_m_per_s")
    _, _, vz = grid(d, "v_z_m_per_s")
    _, _, n = grid(d, "samples")
    step = 4
    R, Z = np.meshgrid(r, z)
    sel = (n > 0)[::step, ::step]
    ax.quiver(R[::step, ::step][sel], Z[::step, ::step][sel], vr[::step, ::step][sel], vz[::step, ::step][sel],
              color="white", scale=8, width=0.002)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_title("poloidal velocity (arrows) over the toroidal speed")
    fig.tight_layout()
    fig.savefig(f"{out}/fig_velocity.png", dpi=130)

    fig, ax = plt.subplots(figsize=(7, 6))
    cut_map(ax, d, "residence_per_m3", "residence probability density / m^-3", occupied)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_title("particle residence probability in the poloidal cut")
    fig.tight_layout()
    fig.savefig(f"{out}/fig_residence.png", dpi=130)

    fig, axes = plt.subplots(2, 1, figsize=(9, 9))
    cut_map(axes[0], d, "particle_collision_rate_1e-4_per_s_mm3", "interparticle collision rate / (1e-4 s^-1 mm^-3)",
            occupied, log=True)
    axes[0].set_title("interparticle collisions (eq. 5), binned where the force peaks")
    cut_map(axes[1], d, "particle_collision_force_N", "mean collision force / N",
            lambda m, g: g > 0)
    for a in axes:
        a.set_xlim(x0, x1)
        a.set_ylim(y0, y1)
    fig.tight_layout()
    fig.savefig(f"{out}/fig_particle_collisions.png", dpi=130)

    p = read(f"{out}/plate_profile.csv")
    w = read(f"{out}/wall_profile.csv")
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    axes[0, 0].plot(p["r_mm"], p["plate_collision_rate_1e-4_per_s_mm2"])
    axes[0, 0].set(xlabel="r / mm", ylabel="rate / (1e-4 s^-1 mm^-2)", title="plate collisions (eq. 6)")
    axes[1, 0].plot(p["r_mm"], p["plate_collision_force_N"])
    axes[1, 0].set(xlabel="r / mm", ylabel="mean force / N")
    axes[0, 1].plot(w["wall_collision_rate_eq7_as_printed_1e-4_per_s_mm2"], w["z_mm"], label="eq. 7 as printed")
    axes[0, 1].plot(w["wall_collision_rate_per_area_1e-4_per_s_mm2"], w["z_mm"], label="per true area (/2 pi)")
    axes[0, 1].set(xlabel="rate / (1e-4 s^-1 mm^-2)", ylabel="z / mm", title="wall collisions")
    axes[0, 1].legend()
    axes[1, 1].plot(w["wall_collision_force_N"], w["z_mm"])
    axes[1, 1].set(xlabel="mean force / N", ylabel="z / mm")
    for a in axes[:, 1]:
        a.set_ylim(0, y1)
    fig.tight_layout()
    fig.savefig(f"{out}/fig_geometry_collisions.png", dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
