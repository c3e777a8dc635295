#!/usr/bin/env bash
# The calibration command end to end: the generator's records (CSV and analyser exports) to
# table1.csv, pellets.csv, contact.toml (accepted by `spheronizer config --config`), the curves
# and a figure per record; with damping on, the effective e is reported below sqrt(K1/K2) and
# --match-restitution K2 brings it back; a bad record is refused naming its file; an output that
# cannot be written (table1.csv and contact.toml are folders) is an error naming it, exit != 0.
set -euo pipefail
gen=$1; tool=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
"$gen" --out "$out/data" --pellets 4 --seed 5
"$tool" calibrate compression "$out"/data/pellet_*.* --out "$out/cal" --damping 0.05 --match-restitution K2 2> "$out/cal.log"
for f in table1.csv pellets.csv contact.toml calibration.json fig_pellet_pellet_001.png fig_pellet_pellet_004.png \
         curves/pellet_002_measured.csv curves/pellet_002_simulated.csv; do
  [ -s "$out/cal/$f" ] || { echo "missing $f"; cat "$out/cal.log"; exit 1; }
done
[ "$(grep -c '^compression_strength,MPa,\|^breakage_force,N,\|^equivalent_coefficient_of_restitution,-,\|^stiffness,N/mm,' "$out/cal/table1.csv")" = 4 ]
[ "$(wc -l < "$out/cal/pellets.csv")" = 5 ]
"$tool" config --config "$out/cal/contact.toml" > "$out/resolved.toml"
python3 - "$out" <<'PY'
import csv, json, sys
out = sys.argv[1]
j = json.load(open(out + "/cal/calibration.json"))
truth = list(csv.DictReader(open(out + "/data/truth.csv")))
pellets = list(csv.DictReader(open(out + "/cal/pellets.csv")))
# the generator's default style, as examples/calibration: its README's worst of 12 records, K1
# 0.05 %, K2 0.78 %, e 0.42 % (+ half of the last digit), the simulated test within 0.101 % of the
# fit's peak force (measured here: K1 0.04 %, K2 0.44 %, e 0.22 %)
for t, p in zip(truth, pellets):
    for a, b, bound in (("K1_N_per_mm", "K1_N_per_mm", 0.00055), ("K2_N_per_mm", "K2_N_per_mm", 0.00785),
                        ("e", "e_stiffness", 0.00425)):
        rel = float(p[b]) / float(t[a]) - 1
        assert abs(rel) <= bound, (t["file"], a, rel)
    assert float(p["sim_max_dev_from_fit_rel"]) <= 0.00101, p
# the handoff: `spheronizer config --config contact.toml` resolves ST = K, ST_wall = 2 K (the
# half-contact picture), the matched CoR and the damping
import tomllib
resolved = tomllib.load(open(out + "/resolved.toml", "rb"))
k = j["K1_N_per_mm"]["mean"]
assert abs(resolved["process"]["ST"] / k - 1) < 1e-5, resolved["process"]
assert abs(resolved["process"]["ST_wall"] / (2 * k) - 1) < 1e-5, resolved["process"]
assert abs(resolved["process"]["CoR"] / j["CoR"] - 1) < 1e-5
assert resolved["material"]["damping"] == 0.05
print("K1 mean %.4f N/mm, e %.4f, matched CoR %.4f, effective e %.4f" % (j["K1_N_per_mm"]["mean"], j["e_stiffness"]["mean"], j["CoR"], j["effective_e_pair"]))
assert j["CoR"] > j["e_stiffness"]["mean"], "with damping the eq.-4 e must rise to keep the effective e"
assert abs(j["effective_e_pair"] - j["e_stiffness"]["mean"]) < 1e-3
PY
grep -q "effective e = " "$out/cal.log"
printf 'displacement_mm,force_N\n0,0\n0.1,0.1\n0.2,0.2\n0.3,0.3\n0.4,0.4\n0.5,0.5\n0.6,0.6\n0.7,0.7\n0.8,0.8\n0.9,0.9\n' > "$out/rising.csv"
if msg=$("$tool" calibrate compression "$out/rising.csv" --out "$out/bad" 2>&1); then echo "accepted a record without unloading"; exit 1; fi
grep -q "rising.csv:11: no unloading branch" <<<"$msg"
mkdir -p "$out/unwritable/table1.csv" "$out/unwritable/contact.toml"
if msg=$("$tool" calibrate compression "$out"/data/pellet_*.* --out "$out/unwritable" --no-simulation --no-figures 2>&1); then
  echo "exit 0 although table1.csv and contact.toml could not be written"; echo "$msg"; exit 1
fi
grep -q "'$out/unwritable/table1.csv': Is a directory" <<<"$msg" || { echo "table1.csv not named: $msg"; exit 1; }
grep -q "'$out/unwritable/contact.toml': Is a directory" <<<"$msg" || { echo "contact.toml not named: $msg"; exit 1; }
if grep -q "written to" <<<"$msg"; then echo "reported as written: $msg"; exit 1; fi
[ -d "$out/unwritable/table1.csv" ] && [ -s "$out/unwritable/pellets.csv" ]  # the others are written
if ls "$out"/unwritable/*.tmp.* >/dev/null 2>&1; then echo "temporaries left behind"; exit 1; fi
echo "calibration command checked"
