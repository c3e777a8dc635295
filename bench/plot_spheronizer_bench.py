#!/usr/bin/python3
"""Table and PNG (particle-steps per second against load, per plate, path and thread count) from a
dem_bench_spheronizer JSON result; the PNG is written beside the JSON. Also the cost against load at
equal contact density: per plate, path and thread count over the loads, ns per particle-step per
core fitted as a + b * (contacts per particle); the residuals say how far the cost departs from
what the contact density alone explains (written as <result>-cost-vs-load.json)."""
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
    cost_vs_load(path, rows)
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


def cost_vs_load(path, rows):
    out = []
    series = sorted({(r[0], r[3], r[2]) for r in rows})
    print("cost vs load at equal contact density: ns/ps/core = a + b * contacts per particle, fitted per series")
    for plate, path_name, threads in series:
        pts = sorted((r[1], r[4]["pair_contacts_per_particle"] + r[4]["wall_contacts_per_particle"],
                      r[4]["ns_per_particle_step_per_core"]) for r in rows
                     if (r[0], r[3], r[2]) == (plate, path_name, threads))
        if len(pts) < 3:
            continue
        n = len(pts)
        mx = sum(p[1] for p in pts) / n
        my = sum(p[2] for p in pts) / n
        sxx = sum((p[1] - mx) ** 2 for p in pts)
        b = sum((p[1] - mx) * (p[2] - my) for p in pts) / sxx if sxx > 0 else 0.0
        a = my - b * mx
        res = [(p[0], p[1], p[2], a + b * p[1], 100.0 * (p[2] / (a + b * p[1]) - 1.0)) for p in pts]
        worst = max(abs(r[4]) for r in res)
        print("  %-17s %-10s %d thr: a = %.1f ns, b = %.1f ns per contact; residuals %s %%; max |residual| %.1f %% (%s 15 %%)"
              % (plate, path_name, threads, a, b, " ".join("%d g %+.1f" % (r[0], r[4]) for r in res), worst,
                 "within" if worst <= 15.0 else "beyond"))
        out.append({"plate": plate, "path": path_name, "threads": threads, "a_ns": a, "b_ns_per_contact": b,
                    "points": [{"load_g": r[0], "contacts_per_particle": r[1], "ns_per_particle_step_per_core": r[2],
                                "fitted": r[3], "residual_percent": r[4]} for r in res],
                    "max_abs_residual_percent": worst})
    json.dump(out, open(path.replace(".json", "-cost-vs-load.json"), "w"), indent=1)


if __name__ == "__main__":
    main(sys.argv[1])
