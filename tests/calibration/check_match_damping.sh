#!/usr/bin/env bash
# `calibrate compression --match-restitution damping` from the command line: the damping can only
# lower the effective e, so with the contact at the calibrated e = sqrt(K1/K2) it is refused naming
# --cor; with --cor 0.5 (a softer K2 = K1/0.25, a longer step) it sets zeta so that the effective e
# meets the calibrated one. Tolerances: the pair's e is the bisection's target (zeta to 1e-6, de/dzeta
# about -1: 1e-4 is ample); the wall contact (K1_wall = 2 K, m_eff = m) has the pair's omega and
# zeta, so the same e up to the discretisation (README: within 0.2 %); contact.toml hands CoR and
# damping to `spheronizer run` (6 significant digits printed: 1e-5).
set -euo pipefail
gen=$1; tool=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
"$gen" --out "$out/data" --pellets 2 --seed 5 > /dev/null
opts="--no-simulation --no-figures --damping 0.05"
if msg=$("$tool" calibrate compression "$out"/data/pellet_*.* --out "$out/no-cor" $opts --match-restitution damping 2>&1); then
  echo "damping matched without a CoR above the target: $msg"; exit 1
fi
grep -q "raise CoR instead); give the contact a higher eq. 4 e with --cor" <<<"$msg" || { echo "$msg"; exit 1; }
"$tool" calibrate compression "$out"/data/pellet_*.* --out "$out/cal" $opts --cor 0.5 --match-restitution damping 2> "$out/cal.log"
grep -q "matched: CoR 0.5 -> 0.5, damping 0.05 -> " "$out/cal.log" || { cat "$out/cal.log"; exit 1; }
"$tool" config --config "$out/cal/contact.toml" > "$out/resolved.toml"
python3 - "$out" <<'PY'
import json, sys, tomllib
out = sys.argv[1]
j = json.load(open(out + "/cal/calibration.json"))
e = j["e_stiffness"]["mean"]
assert j["CoR"] == 0.5, j
assert j["damping"] > 0.05, j  # CoR 0.5 > e: more damping than the 0.05 given
assert abs(j["effective_e_pair"] - e) < 1e-4, (j["effective_e_pair"], e)
assert abs(j["effective_e_wall"] / j["effective_e_pair"] - 1) < 2e-3, (j["effective_e_wall"], j["effective_e_pair"])
r = tomllib.load(open(out + "/resolved.toml", "rb"))
assert abs(r["process"]["CoR"] - 0.5) < 1e-12, r["process"]
assert abs(r["material"]["damping"] / j["damping"] - 1) < 1e-5, (r["material"], j["damping"])
print("matched by damping: CoR 0.5, zeta %.5f, effective e %.5f (pair), %.5f (wall), calibrated e %.5f"
      % (j["damping"], j["effective_e_pair"], j["effective_e_wall"], e))
PY
