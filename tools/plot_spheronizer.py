#!/usr/bin/python3
"""Figures of a spheronizer run, like the seed's Figs 4-10, from its CSV outputs.

usage: /usr/bin/python3 tools/plot_spheronizer.py OUT_DIR

Writes into OUT_DIR:
  fig_velocity.png   poloidal velocity vectors over the toroidal speed (Figs 4-5)
  fig_residence.png  residence probability density in the poloidal cut (Fig 6)
  fig_particle_collisions.png  interparticle collision rate and mean force per cell (Figs 7, 9)
  fig_geometry_collisions.png  plate and wall collision rates and forces (Figs 8, 10)
  fig_collision_distributions.png  per class, the distribution of the collisions' maximum normal
                     force (if OUT_DIR has collision_distributions.csv)
Exit code 3 if matplotlib or numpy cannot be imported.
Axes in mm (r from the axis, z from the stud tops). A class without collisions in the averaging
window gets an empty panel saying so (and a line on stdout), not a traceback.
"""
import csv
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:  # exit code 3: what `spheronizer run` reports as a missing package
    print(f"plot_spheronizer: cannot import {e.name} ({e}); Debian: apt-get install python3-matplotlib python3-numpy",
          file=sys.stderr)
    sys.exit(3)


def read(path):
    with open(path) as f:
        reader = csv.DictReader(f)
        rows = list(reader)
    return {k: np.array([float(r[k]) for r in rows]) for k in reader.fieldnames or []}


NOTED = set()


def empty_panel(ax, note, figure):
    """A panel for a class without collisions: its axes, a note instead of data (said once per figure)."""
    ax.text(0.5, 0.5, note, transform=ax.transAxes, ha="center", va="center", color="0.4")
    if (figure, note) not in NOTED:
        NOTED.add((figure, note))
        print(f"plot_spheronizer: {figure}: {note}")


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


def cut_map(ax, d, key, label, mask, log=False, empty_note=None, figure=""):
    r, z, g = grid(d, key)
    _, _, m = grid(d, "samples")
    g = np.where(mask(m, g), g, np.nan)
    if log:
        g = np.where(g > 0, g, np.nan)
    ax.set_xlabel("r / mm")
    ax.set_ylabel("z / mm")
    ax.set_aspect("equal", adjustable="box")
    if not np.isfinite(g).any():  # nothing to colour (a log or linear scale of no value fails)
        empty_panel(ax, empty_note or f"no data for {label}", figure)
        return r, z
    norm = matplotlib.colors.LogNorm() if log else None
    im = ax.pcolormesh(r, z, g, shading="nearest", norm=norm)
    plt.colorbar(im, ax=ax, label=label)
    return r, z


def profile(ax, x, y, counts, note, figure, vertical=False, **kw):
    """A plate or wall profile; bins without collisions left out; an empty panel if there are none."""
    if counts.sum() == 0:
        empty_panel(ax, note, figure)
        return
    y = np.where(counts > 0, y, np.nan)
    if vertical:
        ax.plot(y, x, **kw)
    else:
        ax.plot(x, y, **kw)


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
    name = "fig_particle_collisions.png"
    none = "no interparticle collisions in the averaging window"
    cut_map(axes[0], d, "particle_collision_rate_1e-4_per_s_mm3", "interparticle collision rate / (1e-4 s^-1 mm^-3)",
            occupied, log=True, empty_note=none, figure=name)
    axes[0].set_title("interparticle collisions (eq. 5), binned where the force peaks")
    cut_map(axes[1], d, "particle_collision_force_N", "mean collision force / N",
            lambda m, g: g > 0, empty_note=none, figure=name)
    for a in axes:
        a.set_xlim(x0, x1)
        a.set_ylim(y0, y1)
    fig.tight_layout()
    fig.savefig(f"{out}/{name}", dpi=130)

    p = read(f"{out}/plate_profile.csv")
    w = read(f"{out}/wall_profile.csv")
    name = "fig_geometry_collisions.png"
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    no_plate, no_wall = "no plate collisions in the averaging window", "no wall collisions in the averaging window"
    pn, wn = p["plate_collisions"], w["wall_collisions"]
    profile(axes[0, 0], p["r_mm"], p["plate_collision_rate_1e-4_per_s_mm2"], pn, no_plate, name)
    axes[0, 0].set(xlabel="r / mm", ylabel="rate / (1e-4 s^-1 mm^-2)", title="plate collisions (eq. 6)")
    profile(axes[1, 0], p["r_mm"], p["plate_collision_force_N"], pn, no_plate, name)
    axes[1, 0].set(xlabel="r / mm", ylabel="mean force / N")
    profile(axes[0, 1], w["z_mm"], w["wall_collision_rate_eq7_as_printed_1e-4_per_s_mm2"], wn, no_wall, name,
            vertical=True, label="eq. 7 as printed")
    if wn.sum() > 0:
        profile(axes[0, 1], w["z_mm"], w["wall_collision_rate_per_area_1e-4_per_s_mm2"], wn, no_wall, name,
                vertical=True, label="per true area (/2 pi)")
        axes[0, 1].legend()
    axes[0, 1].set(xlabel="rate / (1e-4 s^-1 mm^-2)", ylabel="z / mm", title="wall collisions")
    profile(axes[1, 1], w["z_mm"], w["wall_collision_force_N"], wn, no_wall, name, vertical=True)
    axes[1, 1].set(xlabel="mean force / N", ylabel="z / mm")
    for a in axes[:, 1]:
        a.set_ylim(0, y1)
    # the bins the summary's means run over (under_torus, beside_torus; older outputs have none)
    for flag, coord, col, vertical in (("under_torus", p["r_mm"], 0, False), ("beside_torus", w["z_mm"], 1, True)):
        src = p if col == 0 else w
        if flag not in src or not (src[flag] > 0).any():
            continue
        inside = coord[src[flag] > 0]
        lo, hi = inside.min() - 0.5, inside.max() + 0.5
        for a in axes[:, col]:
            (a.axhspan if vertical else a.axvspan)(lo, hi, color="0.85", zorder=0,
                                                  label="bins of the summary's mean" if a is axes[0, col] else None)
        axes[0, col].legend()
    fig.tight_layout()
    fig.savefig(f"{out}/{name}", dpi=130)

    distributions(out)


def distributions(out):
    """Per class, the collisions per bin of maximum normal force (log bins) and the share above the
    largest edge / below the smallest, from collision_distributions.csv."""
    try:
        f = open(f"{out}/collision_distributions.csv")
    except FileNotFoundError:
        return
    with f:
        rows = [r for r in csv.DictReader(f) if r["quantity"] == "max_normal_force"]
    name = "fig_collision_distributions.png"
    classes = ["particle", "plate", "wall", "lid"]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for ax, cls in zip(axes.flat, classes):
        own = [r for r in rows if r["class"] == cls]
        bins = [r for r in own if r["bin"] not in ("below", "above")]
        total = sum(int(r["count"]) for r in own)
        ax.set(xscale="log", xlabel="maximum normal force / N", ylabel="share of collisions per bin",
               title=f"{cls} collisions ({total})")
        if total == 0:
            empty_panel(ax, f"no {cls} collisions in the averaging window", name)
            continue
        lo = np.array([float(r["bin_low"]) for r in bins])
        hi = np.array([float(r["bin_high"]) for r in bins])
        share = np.array([float(r["fraction"]) for r in bins])
        used = np.nonzero(share)[0]
        ax.stairs(share, np.append(lo, hi[-1]), fill=True, alpha=0.6)
        if used.size:
            ax.set_xlim(lo[used[0]], hi[used[-1]])
        outside = {r["bin"]: float(r["fraction"]) for r in own if r["bin"] in ("below", "above")}
        ax.text(0.02, 0.95, f"below {lo[0]:g} N: {outside['below']:.2%}\nat or above {hi[-1]:g} N: "
                f"{outside['above']:.2%}", transform=ax.transAxes, va="top", fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}/{name}", dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
