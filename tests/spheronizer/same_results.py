#!/usr/bin/env python3
"""Two spheronizer output folders hold the same results: fields.csv byte for byte and summary.json
equal in every key but the wall time. Usage: same_results.py REFERENCE_DIR OTHER_DIR [LABEL]"""
import json
import sys

a_dir, b_dir = sys.argv[1], sys.argv[2]
label = sys.argv[3] if len(sys.argv) > 3 else "the runs"
assert open(f"{a_dir}/fields.csv", "rb").read() == open(f"{b_dir}/fields.csv", "rb").read(), \
    f"{label}: fields.csv differ"
a, b = (json.load(open(f"{d}/summary.json")) for d in (a_dir, b_dir))
for s in (a, b):
    s.pop("wall_time_s")
diff = [k for k in a if a[k] != b.get(k)]
assert not diff, f"{label}: summaries differ in {diff}"
print(f"{label}: the same results ({a['collisions']}, {a['steps']} steps)")
