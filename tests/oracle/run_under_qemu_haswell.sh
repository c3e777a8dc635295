#!/usr/bin/env bash
# The oracle tests and the kernel-path choice on an AVX2-only CPU: qemu-user emulating a Haswell
# runs dem_oracle_tests (smaller scenes under emulation). No AVX-512 instruction may run, and an
# avx512 request must be clamped to avx2. Without qemu-x86_64 this reports a skip (exit 77, which
# ctest's SKIP_RETURN_CODE turns into "Not Run (Skipped)") instead of vanishing from the suite.
set -uo pipefail
tests=$1
if ! qemu=$(command -v qemu-x86_64); then
  echo "SKIP: qemu-x86_64 not found, the AVX2-only (Haswell) run cannot be done; install qemu-user"
  exit 77
fi
DEM_ORACLE_PARTICLES=600 DEM_ORACLE_STEPS=150 exec "$qemu" -cpu Haswell "$tests" \
  --gtest_filter='EveryIsa/Oracle.*:KernelPath.*'
