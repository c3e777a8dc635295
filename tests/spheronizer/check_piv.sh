#!/usr/bin/env bash
# `spheronizer piv` on a tiny case, in both camera modes, with a measured distribution: the outputs
# are written, every curve has samples and modes, the distances lie in their ranges, the PIV-like
# speeds (displacement over a 0.5 ms frame, window-averaged) agree with the particles' own within
# 10 % on the mean, and a bad measured file is refused naming its line.
set -euo pipefail
tool=$1; out=$2
rm -rf "$out"; mkdir -p "$out"
S="--set LOAD=60 --set time.settle_s=0.05 --set time.spinup_min_s=0.1 --set time.spinup_max_s=0.1 --set average_s=0.1 --set threads=1"
printf 'velocity m/s,density\n0,0\n0.5,1\n1,2\n1.5,0.5\n2,1\n3,0\n' > "$out/measured.csv"
"$tool" piv $S --out "$out/particles" --measured "$out/measured.csv" 2> "$out/particles.log"
"$tool" piv $S --set piv.mode=piv --out "$out/piv" 2> "$out/piv.log"
for f in piv_distribution.csv piv_modes.csv piv_summary.json piv_curve_dr2mm.csv piv_curve_dr8mm.csv fig_piv.png; do
  [ -s "$out/particles/$f" ] || { echo "missing $f"; exit 1; }
done
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
a = json.load(open(out + "/particles/piv_summary.json"))
b = json.load(open(out + "/piv/piv_summary.json"))
assert a["frames"] > 100, a["frames"]
assert abs(a["frame_interval_s"] - 5e-4) < 0.05 * 5e-4, a["frame_interval_s"]
assert [c["delta_r_mm"] for c in a["curves"]] == [2, 4, 8]
assert a["measured"]["modes_m_s"] == [1, 2], a["measured"]
prev = 0
for ca, cb in zip(a["curves"], b["curves"]):
    assert ca["samples"] >= prev, "a wider delta_r sees at least as many"
    prev = ca["samples"]
    assert ca["modes_m_s"], ca
    assert 0 <= ca["total_variation_to_measured"] <= 1
    assert ca["wasserstein_to_measured_m_s"] >= 0
    rel = abs(cb["mean_speed_m_s"] / ca["mean_speed_m_s"] - 1)
    print("delta_r %g mm: particles %.4f m/s, PIV-like %.4f m/s (%.1f %%)" % (ca["delta_r_mm"], ca["mean_speed_m_s"], cb["mean_speed_m_s"], 100 * rel))
    assert rel < 0.10
PY
printf 'v,p\n0,0\n1,1\n0.5,2\n' > "$out/bad.csv"
if msg=$("$tool" piv $S --out "$out/bad" --measured "$out/bad.csv" 2>&1); then echo "bad file accepted"; exit 1; fi
grep -q "bad.csv':4: velocities must increase" <<<"$msg"
echo "piv command checked"
