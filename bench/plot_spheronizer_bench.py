#!/usr/bin/python3
"""Table and PNG (particle-steps per second against load, per plate, path and thread count) from a
dem_bench_spheronizer JSON result; the PNG is written beside the JSON."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PLATES = {0: "hatched-analytic", 1: "hatched-stl", 2: "flat"}


def main(path):
    data = json.load(open(path))
    rows = []
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            continue
        args = dict(kv.split(":") for kv in b["name"].split("/")[1:] if ":" in kv)
        rows.append((PLATES[int(args["plate"])], int(args["load_g"]), int(args["threads"]),
                     "production" if args["prod"] == "1" else "reference", b))
    print("%-17s %6s %7s %-10s %9s %14s %12s %10s %8s" % ("plate", "load_g", "threads", "path", "particles",
                                                          "ps/s", "ns/ps/core", "pairs/p", "walls/p"))
    for plate, load, threads, path_name, b in sorted(rows, key=lambda r: r[:4]):
        print("%-17s %6d %7d %-10s %9.0f %14.4g %12.1f %10.3f %8.3f" % (
            plate, load, threads, path_name, b["particles"], b["particle_steps_per_s"],
            b["ns_per_particle_step_per_core"], b["pair_contacts_per_particle"], b["wall_contacts_per_particle"]))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    styles = {"production": "-", "reference": ":"}
    colours = {"hatched-analytic": "tab:blue", "hatched-stl": "tab:orange", "flat": "tab:green"}
    for plate in colours:
        for path_name in styles:
            for threads, marker in ((1, "o"), (2, "s")):
                pts = sorted((r[1], r[4]["particle_steps_per_s"]) for r in rows
                             if r[0] == plate and r[3] == path_name and r[2] == threads)
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], styles[path_name], marker=marker,
                            color=colours[plate], label="%s, %s, %d thr" % (plate, path_name, threads))
    ax.set_xlabel("load [g]")
    ax.set_ylabel("particle-steps per second")
    ax.set_yscale("log")
    ctx = data.get("context", {})
    ax.set_title("spheronizer REF, spun up: %s, %s cores" % (ctx.get("cpu_model", "?"), ctx.get("num_cpus", "?")),
                 fontsize=9)
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path.replace(".json", ".png"), dpi=120)
    print("figure:", path.replace(".json", ".png"))


if __name__ == "__main__":
    main(sys.argv[1])
