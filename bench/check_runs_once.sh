#!/usr/bin/env bash
# A benchmark binary run once, briefly (the Bench.*RunsOnce smoke tests): Google Benchmark exits 0
# when a benchmark calls SkipWithError or when the filter matches nothing, so its JSON report is
# read instead: at least one benchmark ran and none reported an error. The one error allowed is a
# per-ISA benchmark skipped because the CPU lacks that ISA ("ISA not supported by this CPU"),
# as long as others ran. No timing is checked. Usage: check_runs_once.sh BINARY [ARGS...]
set -uo pipefail
bin=$1; shift
report=$(mktemp); trap 'rm -f "$report"' EXIT
"$bin" --benchmark_out="$report" --benchmark_out_format=json "$@" || { echo "FAILED: $bin exited $?"; exit 1; }
python3 - "$report" "$bin" <<'PY'
import json, sys
path, binary = sys.argv[1], sys.argv[2]
try:
    with open(path) as f:
        benchmarks = json.load(f).get("benchmarks", [])
except (OSError, ValueError) as e:
    benchmarks = []
skipped = [b for b in benchmarks if b.get("error_occurred") and b.get("error_message") == "ISA not supported by this CPU"]
errors = [b for b in benchmarks if b.get("error_occurred") and b not in skipped]
ran = len(benchmarks) - len(skipped) - len(errors)
for b in errors:
    print("FAILED: %s reported an error: %s" % (b.get("name"), b.get("error_message")))
if ran == 0:
    print("FAILED: %s ran no benchmark (does the filter match any?)" % binary)
if errors or ran == 0:
    sys.exit(1)
print("%d benchmarks ran without error (%d skipped: ISA not on this CPU)" % (ran, len(skipped)))
PY
