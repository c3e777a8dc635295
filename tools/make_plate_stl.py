#!/usr/bin/env python3
"""Writes the spheronizer friction plates as STL (binary by default, --ascii for text).

  hatched: square studs on a square grid (stud on the axis, grid along x and y), only studs whose
           four corners lie within the radius; each stud an open box (top + 4 sides, 10 triangles);
           the groove floor a disk of --segments triangles at z = 0; stud tops at z = depth.
  flat:    the same floor disk alone.

Units: the geometry is given in mm on the command line and written in metres (SI, as the engine
reads it) unless --mm is given. The defaults are the engine's HatchedPlateDef defaults and the
LIGGGHTS peer deck's plate (3 mm studs, 2 mm grooves, 1.5 mm deep, R = 150 mm: 2757 studs,
27,698 triangles).
"""
import argparse
import math
import struct
import sys


def floor_disk(radius, segments):
    tris = []
    for k in range(segments):
        a0, a1 = 2 * math.pi * k / segments, 2 * math.pi * (k + 1) / segments
        tris.append(((0.0, 0.0, 0.0), (radius * math.cos(a0), radius * math.sin(a0), 0.0),
                     (radius * math.cos(a1), radius * math.sin(a1), 0.0)))
    return tris


def stud_box(cx, cy, half, depth):
    x0, x1, y0, y1, z1 = cx - half, cx + half, cy - half, cy + half, depth
    top = [((x0, y0, z1), (x1, y0, z1), (x1, y1, z1)), ((x0, y0, z1), (x1, y1, z1), (x0, y1, z1))]
    sides = []
    # each side as two triangles, counter-clockwise seen from outside (outward normals)
    for (p, q) in (((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))):
        a, b = (p[0], p[1], 0.0), (q[0], q[1], 0.0)
        c, d = (q[0], q[1], z1), (p[0], p[1], z1)
        sides += [(a, b, c), (a, c, d)]
    return top + sides


def hatched(radius, stud, groove, depth, segments):
    pitch, half = stud + groove, 0.5 * stud
    n = int(radius // pitch) + 1
    tris, count = floor_disk(radius, segments), 0
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            u, v = abs(i) * pitch + half, abs(j) * pitch + half
            if u * u + v * v <= radius * radius:
                tris += stud_box(i * pitch, j * pitch, half, depth)
                count += 1
    return tris, count


def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    ux, uy, uz, vx, vy, vz = bx - ax, by - ay, bz - az, cx - ax, cy - ay, cz - az
    nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    length = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
    return nx / length, ny / length, nz / length


def write(path, tris, scale, ascii_stl, name):
    if ascii_stl:
        with open(path, "w") as f:
            f.write(f"solid {name}\n")
            for t in tris:
                f.write("  facet normal %.9g %.9g %.9g\n    outer loop\n" % normal(t))
                for p in t:
                    f.write("      vertex %.12g %.12g %.12g\n" % tuple(scale * c for c in p))
                f.write("    endloop\n  endfacet\n")
            f.write(f"endsolid {name}\n")
    else:
        with open(path, "wb") as f:
            f.write(name.encode()[:80].ljust(80, b" "))
            f.write(struct.pack("<I", len(tris)))
            for t in tris:
                f.write(struct.pack("<3f", *normal(t)))
                for p in t:
                    f.write(struct.pack("<3f", *(scale * c for c in p)))
                f.write(b"\0\0")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("kind", choices=["hatched", "flat"])
    ap.add_argument("output")
    ap.add_argument("--radius", type=float, default=150.0, help="plate radius [mm] (default 150)")
    ap.add_argument("--stud", type=float, default=3.0, help="stud side [mm] (default 3)")
    ap.add_argument("--groove", type=float, default=2.0, help="groove width [mm] (default 2)")
    ap.add_argument("--depth", type=float, default=1.5, help="groove depth [mm] (default 1.5)")
    ap.add_argument("--segments", type=int, default=128, help="floor disk triangles (default 128)")
    ap.add_argument("--ascii", action="store_true", help="ASCII STL instead of binary")
    ap.add_argument("--mm", action="store_true", help="write millimetres instead of metres")
    a = ap.parse_args(argv)
    for key in ("radius", "stud", "groove", "depth"):
        if not getattr(a, key) > 0:
            ap.error(f"--{key} must be > 0 (got {getattr(a, key)})")
    if a.segments < 3:
        ap.error(f"--segments must be >= 3 (got {a.segments})")
    if a.kind == "hatched":
        tris, studs = hatched(a.radius, a.stud, a.groove, a.depth, a.segments)
    else:
        tris, studs = floor_disk(a.radius, a.segments), 0
    write(a.output, tris, 1.0 if a.mm else 1e-3, a.ascii, f"dem {a.kind} plate")
    print(f"{a.output}: {len(tris)} triangles, {studs} studs", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
