#!/usr/bin/env python3
"""What an MPI decomposition of the torus into angular sectors would exchange per step, from a
spun-up state (a LIGGGHTS-style dump, as `spheronizer run` writes spun_up_state.dump).

For S equal sectors about the vessel axis (z through x = y = 0) it counts, per cut between two
sectors: the particles within the halo width h = 2 r_max + skin of the cut plane on either side
(the ghosts a rank needs to find every candidate pair across the cut), the touching pairs across
the cut (their contact history is what the two ranks must agree on), and the particles per
sector (the balance). Bytes per step assume a ghost sends position, velocity and spin (9 doubles,
72 B) every step, and a touching pair across the cut returns its force and both torques (9
doubles, 72 B) from the rank that computes it; a particle that changes sector at a rebuild
carries its 27 state columns (216 B) and each of its contact rows (~70 columns, ~560 B).

Usage: mpi_decomposition.py DUMP --skin-mm S [--sectors 2,4,8,16] [--scale-radius-mm R]
  --scale-radius-mm: also the same torus filled with pellets of this radius (PS-: 0.8 mm), its
  counts scaled from the measured ones (halo volume ~ h, particle number ~ 1/r^3).
Prints a Markdown table.
"""
import argparse
import math
import sys

import numpy as np


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    k = lines.index("ITEM: NUMBER OF ATOMS")
    n = int(lines[k + 1])
    h = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[h].split()[2:]
    data = np.array([list(map(float, l.split())) for l in lines[h + 1 : h + 1 + n]])
    return {c: data[:, i] for i, c in enumerate(cols)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dump")
    ap.add_argument("--skin-mm", type=float, required=True)
    ap.add_argument("--sectors", default="2,4,8,16")
    ap.add_argument("--scale-radius-mm", type=float, default=0.0)
    a = ap.parse_args()
    d = read_dump(a.dump)
    x, y, z, r = d["x"], d["y"], d["z"], d["radius"]
    n = len(x)
    theta = np.arctan2(y, x) % (2 * math.pi)
    rho = np.hypot(x, y)
    skin = a.skin_mm * 1e-3
    h = 2 * r.max() + skin
    # touching pairs (centre distance < r_a + r_b), by a cell sweep
    pos = np.stack([x, y, z], axis=1)
    cell = 2 * r.max()
    keys = np.floor(pos / cell).astype(np.int64)
    from collections import defaultdict

    buckets = defaultdict(list)
    for i, kk in enumerate(map(tuple, keys)):
        buckets[kk].append(i)
    pairs = []
    for kk, members in buckets.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    other = buckets.get((kk[0] + dx, kk[1] + dy, kk[2] + dz))
                    if not other:
                        continue
                    for i in members:
                        for j in other:
                            if j <= i:
                                continue
                            if np.sum((pos[i] - pos[j]) ** 2) < (r[i] + r[j]) ** 2:
                                pairs.append((i, j))
    pairs = np.array(pairs)
    print(f"state: {n} particles, r_max {r.max()*1e3:.2f} mm, skin {a.skin_mm} mm, halo width h = {h*1e3:.2f} mm, "
          f"touching pairs {len(pairs)} ({2*len(pairs)/n:.2f} per particle)\n")
    print("| sectors | particles per sector (min-max) | ghosts per cut (both sides) | ghosts / owned | touching pairs across a cut | bytes per step per rank (ghosts + forces, both cuts) |")
    print("|---|---|---|---|---|---|")
    results = []
    for S in map(int, a.sectors.split(",")):
        width = 2 * math.pi / S
        sector = np.floor(theta / width).astype(int) % S
        counts = np.bincount(sector, minlength=S)
        # distance to the cut at angle k*width: the plane through the axis; |rho sin(theta - k w)|
        ghosts = []
        cross = []
        for k in range(S):
            phi = k * width
            dist = np.abs(rho * np.sin(theta - phi))
            near = (dist < h) & (np.cos(theta - phi) > 0)
            ghosts.append(int(near.sum()))
            a_s, b_s = sector[pairs[:, 0]], sector[pairs[:, 1]]
            left, right = (k - 1) % S, k
            at_cut = near[pairs[:, 0]] & near[pairs[:, 1]]  # both within h of this cut (S = 2: two cuts)
            cross.append(int(np.sum((((a_s == left) & (b_s == right)) | ((a_s == right) & (b_s == left))) & at_cut)))
        g, c = float(np.mean(ghosts)), float(np.mean(cross))
        per_rank = 2 * (g / 2 * 72 + c * 72)  # each rank: its side's ghosts of two cuts, forces of two cuts
        results.append((S, counts, g, c, per_rank))
        print(f"| {S} | {counts.min()}-{counts.max()} | {g:.0f} | {g/ (n/S):.2f} | {c:.0f} | {per_rank/1e3:.1f} kB |")
    if a.scale_radius_mm > 0:
        rs = a.scale_radius_mm * 1e-3
        f_n = (r.mean() / rs) ** 3
        hs = 2 * rs + skin
        print(f"\nthe same torus with r = {a.scale_radius_mm} mm pellets ({n*f_n:.0f} particles; scaled: ghosts x {f_n*hs/h:.1f}, "
              f"cross pairs x {f_n*rs/r.mean():.1f} (a cut's area / a pellet's cross-section), halo width {hs*1e3:.2f} mm):\n")
        print("| sectors | particles per sector | ghosts per cut | ghosts / owned | touching pairs across a cut | bytes per step per rank |")
        print("|---|---|---|---|---|---|")
        for S, counts, g, c, _ in results:
            gs, cs = g * f_n * hs / h, c * f_n * rs / r.mean()
            per = 2 * (gs / 2 * 72 + cs * 72)
            print(f"| {S} | {n*f_n/S:.0f} | {gs:.0f} | {gs/(n*f_n/S):.2f} | {cs:.0f} | {per/1e3:.1f} kB |")


if __name__ == "__main__":
    sys.exit(main())
