#!/usr/bin/env python3
"""The sweep runs its cases cheapest first (README), with each case's cost relative to REF printed
before it starts. Every case folder is given a summary.json of this version (with a torus_shape)
beforehand, so the sweep keeps them all ("<case> is finished, kept", in the order it would run
them) and no simulation runs.

The cost by hand: particles x steps per simulated second, N / dt with N = LOAD / m,
m ~ PS^3, and dt ~ sqrt(m_eff / K2), K2 = ST / CoR^2 (ST_wall follows ST): cost ~ LOAD sqrt(ST) /
(PS^4.5 CoR). Relative to REF (LOAD 600 g, PS 2 mm, ST 0.8 N/mm, CoR 0.25): ROT and CoF change
nothing (1), LOAD+- 2 and 0.5, PS+ 1.2^-4.5 = 0.44, PS- 0.4^-4.5 = 61.8 (README: "about 60x"), ST+-
sqrt(2) and sqrt(1/2), CoR+ 0.5, CoR- 2.5. Printed with 3 significant digits: 5e-3 relative.
Equal costs may run in either order.

usage: check_sweep_order.py SPHERONIZER WORKDIR"""
import os
import re
import shutil
import subprocess
import sys

COST = {"REF": 1.0, "ROT+": 1.0, "ROT-": 1.0, "LOAD+": 2.0, "LOAD-": 0.5, "PS+": 1.2**-4.5, "PS-": 0.4**-4.5,
        "CoR+": 0.5, "CoR-": 2.5, "ST+": 2**0.5, "ST-": 0.5**0.5, "CoF+": 1.0, "CoF-": 1.0}


def main():
    tool, work = sys.argv[1], sys.argv[2]
    if os.path.exists(work):
        shutil.rmtree(work)
    for case in COST:
        os.makedirs(os.path.join(work, case))
        open(os.path.join(work, case, "summary.json"), "w").write('{"torus_shape": {}}\n')
    p = subprocess.run([tool, "sweep", "--out", work], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    planned = re.findall(r"^sweep: (\S+) costs (\S+) x REF$", p.stderr, re.M)
    kept = re.findall(r"^sweep: (\S+) is finished, kept$", p.stderr, re.M)
    assert sorted(c for c, _ in planned) == sorted(COST), planned
    for case, printed in planned:
        assert abs(float(printed) / COST[case] - 1) < 5e-3, (case, printed, COST[case])
    order = [c for c, _ in planned]
    assert kept == order, (kept, order)  # the plan is the order they run in
    costs = [COST[c] for c in order]
    assert all(a <= b * (1 + 1e-12) for a, b in zip(costs, costs[1:])), list(zip(order, costs))
    assert order[0] == "PS+" and order[-1] == "PS-", order
    print("sweep order: " + ", ".join(f"{c} ({x})" for c, x in planned))


if __name__ == "__main__":
    main()
