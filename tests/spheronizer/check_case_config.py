#!/usr/bin/env python3
"""An example case is a valid configuration AND is the configuration used: `spheronizer config
--config CASE` resolves every key of CASE (read here with tomllib) to the case's value, and every
other key to the embedded REF's value (`spheronizer config` with nothing), so a case whose values
are ignored, or one that changes a key it does not hold, fails. REF.toml must hold every key of the
embedded default with its value (README: "cases/REF.toml is the embedded default").

Numbers: the tool keeps SI inside (mm, N/mm, g scaled by 1e-3 and back on output) and prints the
shortest round-trip decimal, so a value comes back within two roundings: relative 1e-15 (2 ulp is
4.4e-16). Strings, booleans and list lengths must be equal.

usage: check_case_config.py SPHERONIZER CASE.toml"""
import math
import os
import subprocess
import sys
import tomllib


def resolved(tool, *args):
    out = subprocess.run([tool, "config", *args], check=True, capture_output=True, text=True).stdout
    return tomllib.loads(out)


def flat(d, prefix=""):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from flat(v, prefix + k + ".")
        else:
            yield prefix + k, v


def same(a, b):
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str):
        return a == b
    if isinstance(a, list) or isinstance(b, list):
        return isinstance(a, list) and isinstance(b, list) and len(a) == len(b) and all(map(same, a, b))
    return math.isclose(float(a), float(b), rel_tol=1e-15, abs_tol=0.0)


def main():
    tool, case = sys.argv[1], sys.argv[2]
    with open(case, "rb") as f:
        given = dict(flat(tomllib.load(f)))
    assert given, f"{case}: no keys"
    got = dict(flat(resolved(tool, "--config", case)))
    ref = dict(flat(resolved(tool)))
    errors = []
    for key, value in given.items():
        if key not in got:
            errors.append(f"{key}: in the case, not in the resolved configuration")
        elif not same(value, got[key]):
            errors.append(f"{key}: the case says {value!r}, the resolved configuration {got[key]!r}")
    for key, value in got.items():
        if key not in given and (key not in ref or not same(value, ref[key])):
            errors.append(f"{key}: not in the case but resolved to {value!r}, REF has {ref.get(key)!r}")
    if os.path.basename(case) == "REF.toml":
        errors += [f"{key}: in the embedded REF, missing from REF.toml" for key in ref if key not in given]
    if errors:
        sys.exit(f"{case}:\n  " + "\n  ".join(errors))
    print(f"{os.path.basename(case)}: {len(given)} keys resolved to the case's values, the other {len(got) - len(given)} to REF's")


if __name__ == "__main__":
    main()
