#!/usr/bin/python3
"""plot_spheronizer.py on constructed output folders where some collision classes have no
collisions: exit 0, no traceback, every figure a PNG, the empty classes named (once) on stdout and
the others not.

usage: /usr/bin/python3 check_plot_empty_class.py PLOT_SCRIPT WORK_DIR
"""
import os
import shutil
import subprocess
import sys

script, work = sys.argv[1], sys.argv[2]
NR, NZ = 30, 20  # 1 mm cells
CLASSES = ("particle", "plate", "wall", "lid")


def write_case(out, counts):
    """A folder as `spheronizer run` writes it, with `counts` collisions per class."""
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    with open(f"{out}/fields.csv", "w") as f:
        f.write("r_mm,z_mm,samples,residence_per_m3,v_r_m_per_s,v_z_m_per_s,v_theta_m_per_s,particle_collisions,"
                "particle_collision_rate_1e-4_per_s_mm3,particle_collision_force_N\n")
        for iz in range(NZ):
            for ir in range(NR):
                torus = ir > 15 and iz < 8
                n = counts["particle"] // 10 if torus and ir < 26 and iz < 4 else 0
                f.write(f"{ir + 0.5},{iz + 0.5},{40 if torus else 0},{1e5 if torus else 0},0.05,-0.02,"
                        f"{0.1 * ir if torus else 0},{n},{0.3 * n},{0.05 if n else 0}\n")
    with open(f"{out}/plate_profile.csv", "w") as f:
        f.write("r_mm,plate_collisions,plate_collision_rate_1e-4_per_s_mm2,plate_collision_force_N\n")
        for ir in range(NR):
            n = counts["plate"] // NR
            f.write(f"{ir + 0.5},{n},{0.01 * n},{0.08 if n else 0}\n")
    with open(f"{out}/wall_profile.csv", "w") as f:
        f.write("z_mm,wall_collisions,wall_collision_rate_eq7_as_printed_1e-4_per_s_mm2,"
                "wall_collision_rate_per_area_1e-4_per_s_mm2,wall_collision_force_N\n")
        for iz in range(NZ):
            n = counts["wall"] // 5 if iz < 5 else 0
            f.write(f"{iz + 0.5},{n},{0.02 * n},{0.02 * n / 6.283185307179586},{0.04 if n else 0}\n")
    with open(f"{out}/collision_distributions.csv", "w") as f:  # CollisionStatistics::write_distributions
        f.write("class,quantity,unit,bin,bin_low,bin_high,count,fraction\n")
        edges = [1e-6 * 10 ** (k / 10) for k in range(91)]
        for cls in CLASSES:
            n = counts[cls]
            hits = {46: n // 2, 50: n - n // 2}  # about 0.05 N and 0.1 N
            f.write(f"{cls},max_normal_force,N,below,{edges[0]},{edges[0]},0,0\n")
            for k in range(90):
                c = hits.get(k, 0)
                f.write(f"{cls},max_normal_force,N,{k},{edges[k]},{edges[k + 1]},{c},{c / n if n else 0}\n")
            f.write(f"{cls},max_normal_force,N,above,{edges[90]},{edges[90]},0,0\n")


FIGURES = ("fig_velocity.png", "fig_residence.png", "fig_particle_collisions.png", "fig_geometry_collisions.png",
           "fig_collision_distributions.png")
failures = []
cases = {
    "no-wall-no-lid": {"particle": 400, "plate": 300, "wall": 0, "lid": 0},
    "no-collisions": {"particle": 0, "plate": 0, "wall": 0, "lid": 0},
    "all-classes": {"particle": 400, "plate": 300, "wall": 50, "lid": 10},
}
for case, counts in cases.items():
    out = f"{work}/{case}"
    write_case(out, counts)
    p = subprocess.run(["/usr/bin/python3", script, out], capture_output=True, text=True)
    if p.returncode != 0 or "Traceback" in p.stderr:
        failures.append(f"{case}: exit {p.returncode}\n{p.stderr}")
        continue
    for fig in FIGURES:
        if not os.path.exists(f"{out}/{fig}"):
            failures.append(f"{case}: {fig} not drawn")
            continue
        with open(f"{out}/{fig}", "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                failures.append(f"{case}: {fig} is not a PNG")
    for cls, n in counts.items():
        said = f"no {cls} collisions in the averaging window" in p.stdout or (
            cls == "particle" and "no interparticle collisions in the averaging window" in p.stdout)
        if said != (n == 0):
            failures.append(f"{case}: {cls} ({n} collisions) {'named' if said else 'not named'} as empty:\n{p.stdout}")
    lines = p.stdout.splitlines()
    if len(lines) != len(set(lines)):
        failures.append(f"{case}: a note repeated:\n{p.stdout}")
    print(f"{case}: ok; {len(lines)} notes")
if failures:
    sys.exit("\n".join(failures))
