#!/usr/bin/env python3
"""Fig. 12's question (issue 17): what gives the seed's second low mode? The camera's speed
distribution (Δr = 8 mm curve) of the PIV case under several choices, on one sheet.
usage: /usr/bin/python3 fig12_variants.py OUT.png LABEL=RUN_DIR ..."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
fig, (a, b) = plt.subplots(2, 1, figsize=(8, 8), sharex=True)
for arg in sys.argv[2:]:
    label, run = arg.split("=", 1)
    rows = list(csv.DictReader(open(f"{run}/piv_distribution.csv")))
    v = [float(r["speed_m_s"]) for r in rows]
    d = [float(r["density_dr8mm"]) for r in rows]
    a.plot(v, d, label=label)
    b.semilogy(v, [max(x, 1e-5) for x in d], label=label)
a.set_ylabel("density [s/m]")
b.set_ylabel("density, log [s/m]")
b.set_xlabel("observed speed |(v_theta, v_z)| [m/s]")
b.set_ylim(1e-4, 3)
a.set_xlim(0, 8)
a.legend()
a.set_title("PIV case (750 rpm, 900 g), wall camera, Δr = 8 mm, 0.5 s")
for ax in (a, b):
    ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=110)
