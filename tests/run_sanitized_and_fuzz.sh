#!/usr/bin/env bash
# The reliability passes of .ci/run (tests/fuzz/README.md), from the repository root:
#   tests/run_sanitized_and_fuzz.sh sanitize   # the suite under ASan+UBSan (g++), build-asan/, ctest -LE slow and -L sanitize
#                                              # (and two long end-to-end runs only with DEM_SANITIZE_ALL=1)
#   tests/run_sanitized_and_fuzz.sh fuzz       # the libFuzzer targets (clang++-14), build-fuzz/, ctest -L fuzz
#   tests/run_sanitized_and_fuzz.sh            # both
# Any sanitizer report fails: reports abort the process and are also written to
# <build>/sanitizer-reports/, which must stay empty (this catches reports in subprocesses whose
# failure a test expects). Environment: DEM_FUZZ_SECONDS (per target, default 30), JOBS (2).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
jobs=${JOBS:-2}
what=${1:-all}

sanitizer_env() {  # $1: report folder
  rm -rf "$1" && mkdir -p "$1"
  export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:log_path=$1/asan"
  export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1:log_path=$1/ubsan"
}
check_reports() {  # $1: report folder
  if [ -n "$(ls -A "$1")" ]; then
    echo "sanitizer reports in $1:" >&2
    for f in "$1"/*; do echo "== $f" >&2; head -n 60 "$f" >&2; done
    return 1
  fi
  echo "no sanitizer reports"
}
phase() { echo "== $1 ($(date -u +%H:%M:%S))"; }

if [ "$what" = all ] || [ "$what" = sanitize ]; then
  b=$root/build-asan
  t0=$(date +%s)
  phase "sanitized build (ASan+UBSan) in $b"
  cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEM_SANITIZE=ON -DDEM_BUILD_BENCH=OFF -DDEM_BUILD_EXAMPLES=OFF >/dev/null
  cmake --build "$b" -j"$jobs"
  t1=$(date +%s)
  phase "sanitized suite: ctest -LE slow, then -L sanitize"
  sanitizer_env "$b/sanitizer-reports"
  status=0
  # The slow tests are left out (among them the two longest end-to-end runs, calibrate 300 s and
  # piv 170 s under the sanitizers here, both clean on 2026-12-16, whose passes the unit tests
  # cover), except those labelled sanitize; DEM_SANITIZE_ALL=1 runs every test.
  if [ "${DEM_SANITIZE_ALL:-0}" = 1 ]; then
    ctest --test-dir "$b" --output-on-failure -j1 || status=1
  else
    ctest --test-dir "$b" -LE slow --output-on-failure -j1 || status=1
    ctest --test-dir "$b" -L sanitize --output-on-failure -j1 || status=1
  fi
  check_reports "$b/sanitizer-reports" || status=1
  unset ASAN_OPTIONS UBSAN_OPTIONS
  t2=$(date +%s)
  echo "sanitized pass: build $((t1 - t0)) s, suite $((t2 - t1)) s"
  [ $status -eq 0 ] || { echo "sanitized pass FAILED" >&2; exit 1; }
fi

if [ "$what" = all ] || [ "$what" = fuzz ]; then
  b=$root/build-fuzz
  cxx=$(command -v clang++-14 || command -v clang++ || true)
  [ -n "$cxx" ] || { echo "no clang++ (bash tools/install_deps.sh installs clang-14)" >&2; exit 1; }
  t0=$(date +%s)
  phase "fuzz build ($cxx, libFuzzer+ASan+UBSan) in $b"
  cmake -S . -B "$b" -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEM_BUILD_FUZZERS=ON -DDEM_BUILD_TESTS=OFF -DDEM_BUILD_BENCH=OFF \
    -DDEM_BUILD_EXAMPLES=OFF -DDEM_FUZZ_SECONDS="${DEM_FUZZ_SECONDS:-30}" >/dev/null
  cmake --build "$b" -j"$jobs" --target dem_fuzzers
  t1=$(date +%s)
  phase "fuzzing: ctest -L fuzz"
  rm -f "$b/tests/fuzz/work/summary.txt"
  # run_fuzzer.sh sets ASAN_OPTIONS/UBSAN_OPTIONS itself; a report is a crash with its input kept
  status=0
  ctest --test-dir "$b" -L fuzz --output-on-failure -j1 || status=1
  t2=$(date +%s)
  cat "$b/tests/fuzz/work/summary.txt" 2>/dev/null || true
  echo "fuzz pass: build $((t1 - t0)) s, fuzzing $((t2 - t1)) s"
  [ $status -eq 0 ] || { echo "fuzz pass FAILED" >&2; exit 1; }
fi
