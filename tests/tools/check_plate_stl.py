#!/usr/bin/env python3
"""Checks the plate STL that tools/make_plate_stl.py writes, from the file itself (read here with
its own binary and ASCII parsers, not the generator's code): the peer deck's plate
(/work/shared/peers/liggghts/README.md: "only studs whose 4 corners are at r <= 150 mm (2757
studs). Groove floor = a 128-segment disk at z = 0, stud tops at z = 1.5 mm. 27,698 triangles")
has 27,698 triangles = 2757 studs x 10 (top 2 + 4 sides x 2) + the 128-triangle floor.

Studs are counted twice, independently: as connected components of triangles sharing a vertex
(the floor disk is one more component), and as pairs of top triangles at z = 1.5 mm. Every stud is
a 3 mm x 3 mm box 1.5 mm high on the 5 mm grid, its four corners within R = 150 mm.

usage: check_plate_stl.py make_plate_stl.py WORKDIR"""
import math
import os
import struct
import subprocess
import sys

PEER_TRIANGLES, PEER_STUDS, PEER_FLOOR = 27698, 2757, 128
R, STUD, PITCH, DEPTH = 150e-3, 3e-3, 5e-3, 1.5e-3


def read_stl(path):
    data = open(path, "rb").read()
    if data[:5] == b"solid" and b"facet" in data[:400]:
        tris, loop = [], []
        for line in data.decode().splitlines():
            w = line.split()
            if w and w[0] == "vertex":
                loop.append(tuple(float(x) for x in w[1:4]))
            elif w and w[0] == "endloop":
                assert len(loop) == 3, loop
                tris.append(tuple(loop))
                loop = []
        return tris
    (n,) = struct.unpack_from("<I", data, 80)
    assert len(data) == 84 + 50 * n, f"{path}: {len(data)} bytes for {n} triangles"
    tris = []
    for k in range(n):
        v = struct.unpack_from("<12f", data, 84 + 50 * k)
        tris.append((tuple(v[3:6]), tuple(v[6:9]), tuple(v[9:12])))
    return tris


def components(tris):
    parent = list(range(len(tris)))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    first = {}
    for k, t in enumerate(tris):
        for p in t:
            key = tuple(round(c, 9) for c in p)  # float32 vertices: the same corner, the same key
            if key in first:
                parent[find(k)] = find(first[key])
            else:
                first[key] = k
    groups = {}
    for k in range(len(tris)):
        groups.setdefault(find(k), []).append(k)
    return list(groups.values())


def check(path):
    tris = read_stl(path)
    assert len(tris) == PEER_TRIANGLES, f"{path}: {len(tris)} triangles, the peer deck's plate has {PEER_TRIANGLES}"
    tol = 1e-7  # float32 of ~0.15 m: 1e-8 m; the ASCII file has 12 digits
    top = [t for t in tris if all(abs(p[2] - DEPTH) < tol for p in t)]
    assert len(top) == 2 * PEER_STUDS, f"{path}: {len(top)} stud-top triangles, expected 2 x {PEER_STUDS}"
    groups = components(tris)
    floor = [g for g in groups if all(abs(p[2]) < tol for k in g for p in tris[k])]
    studs = [g for g in groups if g not in floor]
    assert len(floor) == 1 and len(floor[0]) == PEER_FLOOR, [len(g) for g in floor]
    assert len(studs) == PEER_STUDS, f"{path}: {len(studs)} studs (connected components), peer deck {PEER_STUDS}"
    centres = set()
    for g in studs:
        pts = [p for k in g for p in tris[k]]
        xs, ys, zs = [p[0] for p in pts], [p[1] for p in pts], [p[2] for p in pts]
        assert len(g) == 10, len(g)
        assert abs(max(xs) - min(xs) - STUD) < tol and abs(max(ys) - min(ys) - STUD) < tol, (min(xs), min(ys))
        assert abs(min(zs)) < tol and abs(max(zs) - DEPTH) < tol
        cx, cy = 0.5 * (max(xs) + min(xs)), 0.5 * (max(ys) + min(ys))
        assert abs(cx / PITCH - round(cx / PITCH)) < 1e-4 and abs(cy / PITCH - round(cy / PITCH)) < 1e-4, (cx, cy)
        assert max(math.hypot(x, y) for x, y in zip(xs, ys)) <= R + tol, (cx, cy)
        centres.add((round(cx / PITCH), round(cy / PITCH)))
    # the rule "all four corners within R" keeps every such stud: a missing neighbour is outside
    assert len(centres) == PEER_STUDS, "two studs on one grid point"
    assert (0, 0) in centres, "no stud on the axis"
    for i, j in centres:
        for di, dj in ((1, 0), (0, 1), (-1, 0), (0, -1)):
            if (i + di, j + dj) not in centres:  # a missing neighbour: its far corner beyond R
                u, v = abs(i + di) * PITCH + 0.5 * STUD, abs(j + dj) * PITCH + 0.5 * STUD
                assert u * u + v * v > R * R, ("a stud inside R is missing", i + di, j + dj)
    print(f"{path}: {len(tris)} triangles, {len(studs)} studs (components), {len(top) // 2} stud tops")


def main():
    gen, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    for extra, name in (([], "plate_hatched.stl"), (["--ascii"], "plate_hatched_ascii.stl")):
        path = os.path.join(work, name)
        if os.path.exists(path):
            os.remove(path)
        subprocess.run([sys.executable, gen, "hatched", path] + extra, check=True, stderr=subprocess.DEVNULL)
        check(path)


if __name__ == "__main__":
    main()
