#!/usr/bin/env python3
"""The wall camera's speed distribution (seed Fig. 12: `spheronizer piv`) in the quarter wedge
beside the whole vessel (issue 19): per delta_r curve, the modes, the mean speed, the pellets seen
per frame and the total-variation distance between the normalised histograms, against the same
distance between two wedge replicas (other seeds: the run-to-run scatter).

  piv_compare.py WHOLE_DIR WEDGE_DIR WEDGE_REPLICA_DIR [--out FILE.md]"""
import csv
import json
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
    args = [a for a in sys.argv[1:] if a != "--out"]
    out = sys.argv[sys.argv.index("--out") + 1] if "--out" in sys.argv else None
    if out:
        args.remove(out)
    if len(args) != 3:
        sys.exit(__doc__)
    whole, wedge, replica = args
    hw, hq, hr = histograms(whole), histograms(wedge), histograms(replica)
    sw, sq, sr = (json.load(open(d + "/piv_summary.json")) for d in (whole, wedge, replica))
    lines = ["| curve | modes whole / wedge / wedge replica [m/s] | mean speed whole / wedge / replica [m/s] | seen per frame whole / wedge / replica | TV(whole, wedge) | TV(wedge, replica): the scatter |",
             "|---|---|---|---|---|---|"]
    for cw, cq, cr in zip(sw["curves"], sq["curves"], sr["curves"]):
        key = f"dr{cw['delta_r_mm']:g}mm"
        modes = " / ".join(",".join(f"{m:g}" for m in c["modes_m_s"]) for c in (cw, cq, cr))
        means = " / ".join(f"{c['mean_speed_m_s']:.4g}" for c in (cw, cq, cr))
        seen = " / ".join(f"{c.get('seen_per_frame', c['samples'] / max(1, s['frames'])):.4g}"
                          for c, s in ((cw, sw), (cq, sq), (cr, sr)))
        lines.append(f"| {key} | {modes} | {means} | {seen} | {tv(hw[key], hq[key]):.4f} | {tv(hq[key], hr[key]):.4f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if out:
        open(out, "w").write(text)


if __name__ == "__main__":
    main()
