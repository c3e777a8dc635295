#!/usr/bin/env python3
"""Reduces the windows of bench/peer_side_by_side.sh (JSON lines) to medians per plate, load and
thread count, writes bench/results/peer-<date>.json (with the machine) and prints the table."""
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys


def machine():
    model = "unknown"
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            model = line.split(":", 1)[1].strip()
            break
    flags = open("/proc/cpuinfo").read()
    isa = "avx512" if " avx512f" in flags else "avx2" if " avx2" in flags else "sse2"
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip()
    lig = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "liggghts"], capture_output=True, text=True).stdout
    return {"cpu_model": model, "isa_available": isa, "cores": os.cpu_count(), "kernel": platform.release(),
            "commit": commit, "liggghts_version": lig, "load_average": os.getloadavg()}


def main(results, out_dir):
    rows = [json.loads(l) for l in open(results) if l.strip()]
    keys = sorted({(r["plate"], r["load_g"], r["threads"]) for r in rows})
    table = []
    for plate, load, threads in keys:
        def pick(engine, field):
            # our rows on the plate's triangles (stl) stand against LIGGGHTS' cross-hatched windows
            p = "hatched" if engine == "liggghts" and plate == "stl" else plate
            v = [r[field] for r in rows if (r["engine"], r["plate"], r["load_g"], r["threads"]) == (engine, p, load, threads)]
            return statistics.median(v) if v else None, len(v)
        ours, n_ours = pick("ours", "particle_steps_per_s")
        lig, n_lig = pick("liggghts", "particle_steps_per_s")
        name = {"hatched": "hatched-analytic", "stl": "hatched-stl", "flat": "flat"}[plate]
        table.append({
            "plate": name, "load_g": load, "threads": threads,
            "ours_particle_steps_per_s": ours, "liggghts_particle_steps_per_s": lig,
            "ratio": ours / lig if ours and lig else None,
            "ours_pair_contacts_per_particle": pick("ours", "pair_contacts_per_particle")[0],
            "liggghts_pair_contacts_per_particle": pick("liggghts", "pair_contacts_per_particle")[0],
            "ours_sim_s_per_wall_s": pick("ours", "sim_s_per_wall_s")[0],
            "liggghts_sim_s_per_wall_s": pick("liggghts", "sim_s_per_wall_s")[0],
            "windows": {"ours": n_ours, "liggghts": n_lig},
            "ours_path": next((r.get("path") for r in rows if r["engine"] == "ours"), None),
        })
    stamp = datetime.datetime.utcnow().strftime("%Y%m%dT%H%M%SZ")
    out = {"date": stamp, "machine": machine(), "law": "hooke (LIGGGHTS model hooke tangential history, e 0.25)",
           "time_step_s": 1.8561093e-5, "rows": table, "windows_file": results}
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "peer-%s.json" % stamp)
    json.dump(out, open(path, "w"), indent=1)
    print("%-17s %6s %7s %14s %14s %7s %12s" % ("plate", "load_g", "threads", "ours ps/s", "LIGGGHTS ps/s", "ratio",
                                               "contacts o/L"))
    for r in table:
        print("%-17s %6d %7d %14.4g %14.4g %7.2f %6.2f/%-5.2f" % (r["plate"], r["load_g"], r["threads"],
              r["ours_particle_steps_per_s"] or 0, r["liggghts_particle_steps_per_s"] or 0, r["ratio"] or 0,
              r["ours_pair_contacts_per_particle"] or 0, r["liggghts_pair_contacts_per_particle"] or 0))
    print("written to", path)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
