#!/usr/bin/env python3
"""The law parts' fixtures: one contact's inputs -> the force, torques and history one law
evaluation gives, computed here from the parts' equations as their headers cite them
(kernels/laws/*.inl: the seed's eq. 3-4 with its viscous term, Cundall-Strack, LIGGGHTS 3.8's
hooke, tangential history, rolling_friction cdt/epsd/epsd2 and cohesion sjkr/sjkr2), written
apart from the C++ (plain Python floats, math.pow for the fifth root). The engine's test
(tests/unit/law_fixtures_test.cpp) runs every case on every kernel path and compares.

usage: law_fixture_oracle.py OUT_DIR   (writes one file per law part: OUT_DIR/<part>.txt)
"""
import math
import os
import sys


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def mul(s, a):
    return [s * x for x in a]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def mass(density, r):
    return density * 4.0 / 3.0 * math.pi * r ** 3


def geometry(case, law):
    """Overlap, normal a -> b (a wall: particle -> wall), levers, v_rel, m_eff, R*, spins."""
    a = case["a"]
    ma = mass(law["density"], a["r"])
    if case["kind"] == "pair":
        b = case["b"]
        mb = mass(law["density"], b["r"])
        d = sub(b["x"], a["x"])
        dist = norm(d)
        n = mul(1.0 / dist, d)
        overlap = a["r"] + b["r"] - dist
        la, lb = a["r"] - overlap / 2, b["r"] - overlap / 2
        w = add(mul(la, a["w"]), mul(lb, b["w"]))
        v = add(sub(a["v"], b["v"]), cross(w, n))
        return dict(overlap=overlap, n=n, la=la, lb=lb, v=v, m_eff=ma * mb / (ma + mb),
                    r_eff=a["r"] * b["r"] / (a["r"] + b["r"]), ra=a["r"], rb=b["r"], ma=ma, mb=mb,
                    wa=a["w"], wb=b["w"])
    # the plane z = 0 below the particle
    overlap = a["r"] - a["x"][2]
    n = [0.0, 0.0, -1.0]
    la = a["r"] - overlap / 2
    v = add(a["v"], cross(mul(la, a["w"]), n))
    return dict(overlap=overlap, n=n, la=la, lb=0.0, v=v, m_eff=ma, r_eff=a["r"], ra=a["r"], rb=a["r"], ma=ma,
                mb=0.0, wa=a["w"], wb=[0.0, 0.0, 0.0])


def limit_force(law, fn, coh):
    """The normal force the Coulomb (and rolling) limit sees: F_n, or |F_n + F_coh| with
    LIGGGHTS' tangential_reduce."""
    return abs(fn + coh) if law["cohesion"] != "none" and law["cohesion_tangential_reduce"] else fn


def walton_braun(law, g, h, dt, coh=0.0):
    k1 = law["k_load"]
    k2 = k1 / law["restitution"] ** 2
    zeta = law["normal_damping_ratio"]
    vn = dot(g["v"], g["n"])
    dmax = max(h["overlap_max"], g["overlap"])
    d0 = dmax * (1 - k1 / k2)
    f_ep = max(0.0, min(k1 * g["overlap"], k2 * (g["overlap"] - d0)))
    k = k1 if g["overlap"] >= dmax else k2
    fn = max(0.0, f_ep + 2 * zeta * math.sqrt(g["m_eff"] * k) * vn) if f_ep > 0 else 0.0
    # Cundall-Strack: the old spring turned into the tangent plane keeping its length, + v_t dt
    kt = law["tangential_stiffness_ratio"] * k1
    vt = sub(g["v"], mul(vn, g["n"]))
    s = h["spring"]
    p = sub(s, mul(dot(s, g["n"]), g["n"]))
    s = add(mul(norm(s) / norm(p), p) if norm(p) > 0 else [0.0] * 3, mul(dt, vt))
    gamma_t = 2 * law["tangential_damping_ratio"] * math.sqrt(g["m_eff"] * kt)
    ft = sub(mul(-kt, s), mul(gamma_t, vt))
    fl = limit_force(law, fn, coh)
    if norm(ft) > law["friction"] * fl:
        ft = mul(law["friction"] * fl / norm(ft), ft)
        s = mul(-1.0 / kt, ft)
    return dict(fn=fn, ft=ft, overlap_max=dmax, spring=s, kn=k1, kt=kt, elastic=f_ep)


def hooke(law, g, h, dt, coh=0.0):
    y, vc, e = law["young_modulus"], law["characteristic_velocity"], law["restitution"]
    r, m = g["r_eff"], g["m_eff"]
    kn = 16.0 / 15.0 * math.sqrt(r) * y * math.pow(15.0 * m * vc * vc / (16.0 * math.sqrt(r) * y), 0.2)
    gamma = math.sqrt(4 * m * kn / (1 + (math.pi / math.log(e)) ** 2))
    vn = dot(g["v"], g["n"])
    fn = kn * g["overlap"] + gamma * vn
    # LIGGGHTS' history: s += v_t dt, projected; Coulomb on |F_n|; the dashpot only while sticking
    vt = sub(g["v"], mul(vn, g["n"]))
    s = add(h["spring"], mul(dt, vt))
    s = sub(s, mul(dot(s, g["n"]), g["n"]))
    ft = mul(-kn, s)
    limit = law["friction"] * abs(limit_force(law, fn, coh))
    if dot(ft, ft) > limit * limit:
        ft = mul(limit / norm(ft), ft)
        s = mul(-1.0 / kn, ft)
    else:
        ft = sub(ft, mul(gamma, vt))
    return dict(fn=fn, ft=ft, overlap_max=max(h["overlap_max"], g["overlap"]), spring=s, kn=kn, kt=kn,
                elastic=kn * g["overlap"])


def cohesion_force(law, g, pair):
    k, d = law["cohesion_energy_density"], g["overlap"]
    if law["cohesion"] == "none":
        return 0.0
    ra, rb = g["ra"], g["rb"]
    if law["cohesion"] == "sjkr":
        if pair:  # pi a^2, a from the lens: x = (c^2 - rb^2 + ra^2) / (2 c), a^2 = ra^2 - x^2
            c = ra + rb - d
            x = (c * c - rb * rb + ra * ra) / (2 * c)
            area = math.pi * (ra * ra - x * x)
        else:
            area = math.pi * (ra * ra - (ra - d) ** 2)
    else:
        area = 4 * math.pi * g["r_eff"] * d if pair else 2 * math.pi * ra * d
    return -k * area


def rolling(law, g, h, out, dt, pair, coh=0.0):
    """The torque b gets (a gets its opposite) and the new spring."""
    model, mu, eta = law["rolling"], law["rolling_friction"], law["rolling_damping"]
    n = g["n"]
    if pair:
        wr = sub(g["wa"], g["wb"])
        ia, ib = g["ma"] * g["ra"] ** 2, g["mb"] * g["rb"] ** 2
        inertia = 1.4 * ia * ib / (ia + ib)
    else:
        wr = mul((g["ra"] - g["overlap"] / 2) / (g["ra"] - g["overlap"]), g["wa"])
        inertia = 1.4 * g["ma"] * g["ra"] ** 2
    rs = g["r_eff"]
    m = h["rolling"]
    if model == "cdt":
        t = mul(mu * out["elastic"] * rs / norm(wr), wr) if norm(wr) > 0 else [0.0] * 3
        return sub(t, mul(dot(t, n), n)), m
    wt = sub(wr, mul(dot(wr, n), n))
    kr = 2.25 * out["kn"] * mu * mu * rs * rs if model == "epsd" else out["kt"] * rs * rs
    m = add(m, mul(kr * dt, wt))
    # the normal part's F_n, without cohesion (with tangential_reduce: with it)
    limit = mu * rs * abs(out["fn"] + coh if law["cohesion"] != "none" and law["cohesion_tangential_reduce"] else out["fn"])
    capped = norm(m) > limit
    if capped:
        m = mul(limit / norm(m), m)
    if model == "epsd2" or capped:
        return m, m
    return add(m, mul(eta * 2 * math.sqrt(inertia * kr), wt)), m


def evaluate(law, case):
    g = geometry(case, law)
    h = case["history"]
    pair = case["kind"] == "pair"
    coh = cohesion_force(law, g, pair)
    out = (hooke if law["model"] == "hooke" else walton_braun)(law, g, h, case["dt"], coh)
    fn = out["fn"] + coh
    fa = sub(out["ft"], mul(fn, g["n"]))
    c = cross(g["n"], out["ft"])
    ta, tb = mul(g["la"], c), mul(g["lb"], c)
    rt, rspring = [0.0] * 3, h["rolling"]
    if law["rolling"] != "none":
        t, rspring = rolling(law, g, h, out, case["dt"], pair, coh)
        rt = mul(-1.0, t)
        ta = sub(ta, t)
        if pair:
            tb = add(tb, t)
    return dict(normal_force=fn, force_a=fa, torque_a=ta, torque_b=tb, overlap_max=out["overlap_max"],
                spring=out["spring"], rolling=rspring, rolling_torque=rt, cohesion_force=coh)


def vec(v):
    return ",".join(repr(float(x)) for x in v)


LAW_KEYS = ["model", "density", "k_load", "restitution", "friction", "tangential_stiffness_ratio",
            "normal_damping_ratio", "tangential_damping_ratio", "young_modulus", "characteristic_velocity",
            "rolling", "rolling_friction", "rolling_damping", "cohesion", "cohesion_energy_density",
            "cohesion_tangential_reduce"]


def base_law(**kw):
    law = dict(model="walton_braun", density=1500.0, k_load=800.0, restitution=0.25, friction=0.5,
               tangential_stiffness_ratio=2.0 / 7.0, normal_damping_ratio=0.1, tangential_damping_ratio=0.05,
               young_modulus=2.0 / (2 * (1 - 0.09) / 5e6), characteristic_velocity=0.1, rolling="none",
               rolling_friction=0.0, rolling_damping=0.0, cohesion="none", cohesion_energy_density=0.0,
               cohesion_tangential_reduce=0)
    law.update(kw)
    return law


def cases():
    """States that reach each branch: loading, unloading and reloading (Walton-Braun), sticking and
    slipping, a turned spring, spins, pairs of unequal spheres and a sphere on a plane."""
    r1, r2 = 0.002, 0.0015
    out = []
    for kind in ["pair", "wall"]:
        for name, overlap, va, wa, wb, hist in [
            ("loading", 2e-5, [0.05, 0.01, 0.0], [0.0, 3.0, 1.0], [1.0, 0.0, -2.0],
             dict(overlap_max=1e-5, spring=[0.0, 1e-7, 2e-8], rolling=[0.0, 1e-9, 0.0])),
            ("unloading", 3e-5, [-0.04, 0.0, 0.02], [2.0, -5.0, 0.0], [0.0, 4.0, 0.0],
             dict(overlap_max=3.1e-5, spring=[1e-7, -3e-7, 5e-8], rolling=[2e-9, 0.0, -1e-9])),
            ("reloading inside delta_0", 2e-5, [0.03, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0],
             dict(overlap_max=8e-5, spring=[0.0, 0.0, 0.0], rolling=[0.0, 0.0, 0.0])),
            ("slipping", 1e-5, [0.0, 0.5, -0.3], [10.0, 0.0, 20.0], [-5.0, 3.0, 0.0],
             dict(overlap_max=1e-5, spring=[0.0, 2e-5, 0.0], rolling=[0.0, 2e-6, 0.0])),
            ("fresh", 4e-6, [0.1, -0.02, 0.01], [0.0, 50.0, 0.0], [0.0, -30.0, 0.0],
             dict(overlap_max=0.0, spring=[0.0, 0.0, 0.0], rolling=[0.0, 0.0, 0.0]))]:
            if kind == "pair":
                # b off the x axis: a normal that is not a coordinate axis
                u = [0.8, 0.48, 0.36]
                un = norm(u)
                u = [x / un for x in u]
                dist = r1 + r2 - overlap
                c = dict(kind="pair", name=name, dt=2e-6,
                         a=dict(r=r1, x=[0.0, 0.0, 0.0], v=va, w=wa),
                         b=dict(r=r2, x=mul(dist, u), v=[0.01, 0.0, -0.02], w=wb), history=hist)
            else:
                c = dict(kind="wall", name=name, dt=2e-6, a=dict(r=r1, x=[0.001, -0.002, r1 - overlap], v=va, w=wa),
                         history=hist)
            out.append(c)
    return out


def write(path, title, law, all_cases):
    with open(path, "w") as f:
        f.write(f"# {title}\n# written by tools/law_fixture_oracle.py from the parts' equations; read by\n"
                "# tests/unit/law_fixtures_test.cpp. SI units. A pair: b's centre as given; a wall: the plane z = 0.\n")
        f.write("law " + " ".join(f"{k}={law[k]!r}" if isinstance(law[k], float) else f"{k}={law[k]}"
                                  for k in LAW_KEYS) + "\n")
        for c in all_cases:
            e = evaluate(law, c)
            f.write(f"\ncase {c['kind']} {c['name'].replace(' ', '_')} dt={c['dt']!r}\n")
            for who in ["a", "b"] if c["kind"] == "pair" else ["a"]:
                p = c[who]
                f.write(f"{who} r={p['r']!r} x={vec(p['x'])} v={vec(p['v'])} w={vec(p['w'])}\n")
            h = c["history"]
            f.write(f"history overlap_max={h['overlap_max']!r} spring={vec(h['spring'])} rolling={vec(h['rolling'])}\n")
            f.write("expect " + " ".join(f"{k}={vec(v) if isinstance(v, list) else repr(float(v))}"
                                         for k, v in e.items()) + "\n")


def main():
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    hooke_law = dict(model="hooke", restitution=0.5)
    parts = [
        ("walton_braun", "the seed's law: Walton-Braun normal (eq. 3-4, viscous term) + Cundall-Strack tangential",
         base_law()),
        ("hooke", "LIGGGHTS 3.8 hooke normal + tangential history", base_law(**hooke_law)),
        ("rolling_cdt", "rolling_friction cdt on the hooke law", base_law(**hooke_law, rolling="cdt",
                                                                          rolling_friction=0.05)),
        ("rolling_epsd", "rolling_friction epsd on the hooke law", base_law(**hooke_law, rolling="epsd",
                                                                            rolling_friction=0.05,
                                                                            rolling_damping=0.3)),
        ("rolling_epsd2", "rolling_friction epsd2 on the hooke law", base_law(**hooke_law, rolling="epsd2",
                                                                              rolling_friction=0.05)),
        ("rolling_epsd_walton_braun", "rolling_friction epsd on the seed's law (kn = K1)",
         base_law(rolling="epsd", rolling_friction=0.05, rolling_damping=0.3)),
        ("cohesion_sjkr", "cohesion sjkr on the hooke law", base_law(**hooke_law, cohesion="sjkr",
                                                                     cohesion_energy_density=2e4)),
        ("cohesion_sjkr2", "cohesion sjkr2 on the seed's law", base_law(cohesion="sjkr2",
                                                                         cohesion_energy_density=2e4)),
        ("cohesion_sjkr_reduce", "cohesion sjkr with tangential_reduce on the hooke law, with epsd rolling",
         base_law(**hooke_law, cohesion="sjkr", cohesion_energy_density=1e5, cohesion_tangential_reduce=1,
                  rolling="epsd", rolling_friction=0.05, rolling_damping=0.3)),
        ("cohesion_sjkr2_reduce", "cohesion sjkr2 with tangential_reduce on the seed's law",
         base_law(cohesion="sjkr2", cohesion_energy_density=1e5, cohesion_tangential_reduce=1)),
    ]
    for name, title, law in parts:
        write(os.path.join(out_dir, name + ".txt"), title, law, cases())
    print(f"wrote {len(parts)} fixture files to {out_dir}")


if __name__ == "__main__":
    main()
