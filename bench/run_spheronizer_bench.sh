#!/usr/bin/env bash
# The end-to-end spheronizer benchmarks (dem_bench_spheronizer): REF in its spun-up state at
# 300-1200 g, analytic hatched / STL hatched / flat plates, 1 and 2 threads, reference and
# production paths. Default: every load on the analytic hatched plate and 600 g on all three;
# --all: every combination. Spun-up states are made once and cached in build/bench-cache/.
# Writes bench/results/<cpu>-<cores>c/<date>-spheronizer.json (Google Benchmark JSON with the
# machine: CPU model, ISA, cores, compiler and flags (dem_build_info), commit, load average),
# prints a table and draws bench/results/<cpu>-<cores>c/<date>-spheronizer.png (throughput vs load).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
filter='BM_Spheronizer/load_g:[0-9]+/plate:0/|BM_Spheronizer/load_g:600/'
[ "${1:-}" = "--all" ] && filter='BM_Spheronizer'
cmake --build "$build" -j2 --target dem_bench_spheronizer > /dev/null
machine=$(grep -m1 "model name" /proc/cpuinfo | sed 's/.*: //; s/[^A-Za-z0-9]\+/-/g; s/-$//')-$(nproc)c
out=$root/bench/results/$machine
mkdir -p "$out"
stamp=$(date -u +%Y%m%dT%H%M%SZ)
"$build/bench/dem_bench_spheronizer" --benchmark_filter="$filter" --benchmark_out="$out/$stamp-spheronizer.json" \
  --benchmark_out_format=json --benchmark_counters_tabular=true
/usr/bin/python3 "$root/bench/plot_spheronizer_bench.py" "$out/$stamp-spheronizer.json"
