"""Medians of the interleaved runs in this folder: python3 summarize.py"""
import glob, json, statistics, re
def load(pattern):
    out = {}
    for f in sorted(glob.glob(pattern)):
        for b in json.load(open(f))["benchmarks"]:
            if b.get("run_type") == "aggregate": continue
            m = re.search(r"plate:(\d)/threads:(\d)", b["name"])
            out.setdefault((m.group(1), m.group(2)), []).append(b)
    return out
def med(bs, key): return statistics.median(b[key] for b in bs)
plate = {"0": "REF 600 g hatched (Walton-Braun, 6.96 us)", "3": "the peer's case (hooke, 1.856e-5 s, skin 3 mm)"}
before, after = load("ab_before_*.json"), load("ab_main_*.json")
print("| case | threads | before [M particle-steps/s] | after | after/before | pair us/step before -> after |")
print("|---|---|---|---|---|---|")
for k in sorted(before):
    b, a = before[k], after[k]
    print(f"| {plate[k[0]]} | {k[1]} | {med(b,'particle_steps_per_s')/1e6:.2f} | {med(a,'particle_steps_per_s')/1e6:.2f} | {med(a,'particle_steps_per_s')/med(b,'particle_steps_per_s'):.3f} | {med(b,'pair_us_per_step'):.0f} -> {med(a,'pair_us_per_step'):.0f} |")
print()
print("| skin [mm] | threads | M particle-steps/s | rebuilds per 1000 steps | pair us/step | upkeep us/step |")
print("|---|---|---|---|---|---|")
for skin in (3, 4, 5, 6):
    s = load(f"skin{skin}_*.json")
    for k in sorted(s):
        print(f"| {skin} | {k[1]} | {med(s[k],'particle_steps_per_s')/1e6:.2f} | {med(s[k],'rebuilds_per_1000_steps'):.1f} | {med(s[k],'pair_us_per_step'):.0f} | {med(s[k],'upkeep_us_per_step'):.0f} |")
