#!/usr/bin/env bash
# Runs the engine's benchmarks and keeps the results with the machine they came from:
#   bench/results/<cpu>-<cores>c/<date>-<binary>.json  (Google Benchmark JSON with a context block:
#   CPU model, caches, build_info with the ISA paths, commit) and prints the tables.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
cmake --build "$build" -j2 --target dem_bench_step dem_bench_passes > /dev/null
machine=$(grep -m1 "model name" /proc/cpuinfo | sed 's/.*: //; s/[^A-Za-z0-9]\+/-/g; s/-$//')-$(nproc)c
out=$root/bench/results/$machine
mkdir -p "$out"
stamp=$(date -u +%Y%m%dT%H%M%SZ)
for b in dem_bench_passes dem_bench_step; do
  "$build/bench/$b" --benchmark_min_time="${MIN_TIME:-0.5}" --benchmark_repetitions="${REPS:-3}" \
    --benchmark_report_aggregates_only=true --benchmark_out="$out/$stamp-$b.json" --benchmark_out_format=json
done
echo "results in $out"
