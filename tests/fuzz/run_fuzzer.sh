#!/usr/bin/env bash
# One bounded libFuzzer run (ctest's Fuzz.<name>):
#   run_fuzzer.sh FUZZER NAME SECONDS SEED_CORPUS WORK_DIR [SEED_GENERATOR]
# The seeds (and, with a generator, seeds written by the current code) are copied into
# WORK_DIR/corpus, which the fuzzer grows; crashes land in WORK_DIR/artifacts/. Prints one
# summary line (executions, corpus, crashes), also appended to WORK_DIR/../summary.txt.
set -uo pipefail
fuzzer=$1 name=$2 seconds=$3 seeds=$4 work=$5 generator=${6:-}
rm -rf "$work/corpus" "$work/artifacts"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$seeds"/* "$work/corpus/" 2>/dev/null || true
rm -f "$work/corpus/README.md"
if [ -n "$generator" ]; then
  "$generator" "$work/corpus" || { echo "seed generator failed" >&2; exit 1; }
fi
# any sanitizer report is fatal; leaks too
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:abort_on_error=1:print_stacktrace=1}
start=$(date +%s)
"$fuzzer" -max_total_time="$seconds" -print_final_stats=1 -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
  -artifact_prefix="$work/artifacts/" "$work/corpus" > "$work/log.txt" 2>&1
rc=$?
end=$(date +%s)
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log.txt" | tail -1)
# crash-, leak-, oom-, timeout- files fail the test; slow-unit- files (> 10 s) are only counted
crashes=$(find "$work/artifacts" -type f ! -name 'slow-unit-*' | wc -l)
slow=$(find "$work/artifacts" -type f -name 'slow-unit-*' | wc -l)
corpus=$(find "$work/corpus" -type f | wc -l)
line="fuzz $name: ${execs:-?} executions in $((end - start)) s, corpus $corpus inputs, crashes $crashes, slow units $slow, exit $rc"
echo "$line"
echo "$line" >> "$work/../summary.txt"
if [ $rc -ne 0 ] || [ "$crashes" -ne 0 ]; then
  tail -n 80 "$work/log.txt"
  echo "inputs that failed (copy into tests/fuzz/regressions/$name/ once fixed):" >&2
  find "$work/artifacts" -type f ! -name 'slow-unit-*' >&2
  exit 1
fi
grep -E '^(#[0-9]+ +DONE|stat::)' "$work/log.txt" || true
