#!/usr/bin/env python3
"""The wall camera's speed distribution (seed Fig. 12: `spheronizer piv`) in the quarter wedge
beside the whole vessel (issue 19), replicas of each (other seeds). Per delta_r curve: the modes,
the mean seen speed with the difference of the groups' means in units of its standard error (the
replicas' pooled sd x sqrt(1/n_whole + 1/n_wedge)), the pellets seen per frame, and the
total-variation distance between normalised histograms: its largest value within each group (the
run-to-run scatter) beside its range across the groups.

  piv_compare.py --whole DIR DIR... --wedge DIR DIR... [--out FILE.md]"""
import csv
import itertools
import json
import math
import sys


def histograms(d):
    rows = list(csv.DictReader(open(d + "/piv_distribution.csv")))
    out = {}
    for key in rows[0]:
        if key.startswith("histogram_"):
            h = [float(r[key]) for r in rows]
            s = sum(h)
            out[key[len("histogram_"):]] = [x / s for x in h] if s > 0 else h
    return out


def tv(a, b):
    return 0.5 * sum(abs(x - y) for x, y in zip(a, b))


def main():
    groups, key, out = {"--whole": [], "--wedge": []}, None, None
    args = sys.argv[1:]
    i = 0
    while i < len(args):
        if args[i] == "--out":
            out = args[i + 1]
            i += 2
            continue
        if args[i] in groups:
            key = args[i]
        elif key:
            groups[key].append(args[i])
        else:
            sys.exit(__doc__)
        i += 1
    whole, wedge = groups["--whole"], groups["--wedge"]
    if len(whole) < 2 or len(wedge) < 2:
        sys.exit(__doc__)
    hist = {d: histograms(d) for d in whole + wedge}
    summ = {d: json.load(open(d + "/piv_summary.json")) for d in whole + wedge}
    lines = [f"Whole vessel: {len(whole)} runs; quarter wedge: {len(wedge)} runs.", "",
             "| curve | modes whole; wedge [m/s] | mean seen speed whole; wedge [m/s] | z of the means' difference | seen per frame whole; wedge | TV within whole | TV within wedge | TV whole-wedge (min-max) |",
             "|---|---|---|---|---|---|---|---|"]
    for n, c0 in enumerate(summ[whole[0]]["curves"]):
        k = f"dr{c0['delta_r_mm']:g}mm"
        curve = lambda d: summ[d]["curves"][n]
        modes = "; ".join(" ".join(",".join(f"{m:g}" for m in curve(d)["modes_m_s"]) for d in g) for g in (whole, wedge))
        a = [curve(d)["mean_speed_m_s"] for d in whole]
        b = [curve(d)["mean_speed_m_s"] for d in wedge]
        ma, mb = sum(a) / len(a), sum(b) / len(b)
        ss = sum((x - ma) ** 2 for x in a) + sum((x - mb) ** 2 for x in b)
        se = math.sqrt(ss / (len(a) + len(b) - 2)) * math.sqrt(1 / len(a) + 1 / len(b))
        z = (mb - ma) / se if se > 0 else 0.0
        means = "; ".join(" ".join(f"{x:.4g}" for x in g) for g in (a, b))
        seen = "; ".join(" ".join(f"{curve(d).get('seen_per_frame', curve(d)['samples'] / max(1, summ[d]['frames'])):.4g}"
                                  for d in g) for g in (whole, wedge))
        within_whole = max(tv(hist[x][k], hist[y][k]) for x, y in itertools.combinations(whole, 2))
        within_wedge = max(tv(hist[x][k], hist[y][k]) for x, y in itertools.combinations(wedge, 2))
        across = [tv(hist[x][k], hist[y][k]) for x in whole for y in wedge]
        lines.append(f"| {k} | {modes} | {means} | {z:+.2f} | {seen} | {within_whole:.4f} | {within_wedge:.4f} | "
                     f"{min(across):.4f}-{max(across):.4f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if out:
        open(out, "w").write(text)


if __name__ == "__main__":
    main()
