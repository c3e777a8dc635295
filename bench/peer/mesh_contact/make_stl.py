#!/usr/bin/env python3
"""Write the ASCII STL of a 20 mm x 20 mm floor (z = 0) with one 4 x 4 x 1 mm cuboid stud in the middle.

The floor is a 3 x 3 grid of rectangles (lines at -10, -2, 2, 10 mm) without the centre cell, each
rectangle split into two right triangles; the stud has 2 top triangles and 2 per side (no bottom).
Every interior edge is shared by exactly two triangles, there are no T-junctions, no obtuse triangles.
Winding: normals point up (floor, top) or outward (sides).

usage: python3 make_stl.py ORDER OUT.stl     ORDER = floor_first (floor, sides, top) | top_first (top, sides, floor)
Triangle ids in LIGGGHTS = 0-based position in the file.  A table of ids is printed to stdout.
"""
import sys

mm = 1e-3
g = [-10.0, -2.0, 2.0, 10.0]   # grid lines (mm)
H = 1.0                        # stud height (mm)
a = 2.0                        # stud half width (mm)

def floor_tris():
    tris = []
    for j in range(3):
        for i in range(3):
            if i == 1 and j == 1:
                continue                     # stud footprint
            x0, x1, y0, y1 = g[i], g[i + 1], g[j], g[j + 1]
            p00, p10, p11, p01 = (x0, y0, 0.0), (x1, y0, 0.0), (x1, y1, 0.0), (x0, y1, 0.0)
            tris.append(("floor cell(%d,%d) a" % (i, j), (p00, p10, p11)))   # ccw seen from +z
            tris.append(("floor cell(%d,%d) b" % (i, j), (p00, p11, p01)))
    return tris

def top_tris():
    p00, p10, p11, p01 = (-a, -a, H), (a, -a, H), (a, a, H), (-a, a, H)
    return [("top a (y<x)", (p00, p10, p11)), ("top b (y>x)", (p00, p11, p01))]

def side_tris():
    tris = []
    # each side: bottom edge b0->b1 (ccw seen from outside), top edge t1->t0
    sides = {
        "side -y": ((-a, -a), (a, -a)),
        "side +x": ((a, -a), (a, a)),
        "side +y": ((a, a), (-a, a)),
        "side -x": ((-a, a), (-a, -a)),
    }
    for name, ((xa, ya), (xb, yb)) in sides.items():
        b0, b1 = (xa, ya, 0.0), (xb, yb, 0.0)
        t0, t1 = (xa, ya, H), (xb, yb, H)
        tris.append((name + " a (lower)", (b0, b1, t1)))
        tris.append((name + " b (upper)", (b0, t1, t0)))
    return tris

def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    u = (bx - ax, by - ay, bz - az); v = (cx - ax, cy - ay, cz - az)
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    m = sum(c * c for c in n) ** 0.5
    return tuple(c / m for c in n)

def main():
    order, out = sys.argv[1], sys.argv[2]
    if order == "floor_first":
        tris = floor_tris() + side_tris() + top_tris()
    elif order == "top_first":
        tris = top_tris() + side_tris() + floor_tris()
    else:
        sys.exit("ORDER must be floor_first or top_first")
    with open(out, "w") as f:
        f.write("solid floor_stud\n")
        for name, t in tris:
            n = normal(t)
            f.write("  facet normal %.6e %.6e %.6e\n    outer loop\n" % n)
            for p in t:
                f.write("      vertex %.9e %.9e %.9e\n" % tuple(c * mm for c in p))
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid floor_stud\n")
    for i, (name, t) in enumerate(tris):
        print("%2d  %-22s  %s" % (i, name, "  ".join("(%g,%g,%g)" % p for p in t)))

main()
