// dem_bench_machine: what a second thread can give on this machine at all, for kinds of work the
// engine's passes are made of; the ceiling against which the engine's 1 -> 2 thread scaling is read.
//   compute:       four independent FMA chains in registers (no memory traffic): latency-bound,
//                  so two hardware threads of one core also give 2x here
//   compute_wide:  48 independent multiply-add chains (vectorised: enough in flight to fill the
//                  FMA ports): throughput-bound, so two hardware threads of one core give ~1x and
//                  two cores 2x. This one tells whether the two vCPUs are two cores.
//   stream:        sum of a per-thread array far larger than L2 (bandwidth)
//   pointer_chase: a dependent random walk over a per-thread array (memory latency), at an
//                  L2-sized (1 MiB) and a large (256 MiB) working set
// Each benchmark runs at 1 and 2 threads, every thread on its own data; items/s are summed over
// the threads by Google Benchmark (UseRealTime), so "2 threads / 1 thread" is the machine's scaling
// for that kind of work.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace {

void BM_Compute(benchmark::State& state) {
  double a = 1.0, b = 1.1, c = 1.2, d = 1.3;
  const double m = 0.999999, k = 1e-7;
  constexpr int kInner = 4096;
  for (auto _ : state) {
    for (int i = 0; i < kInner; ++i) {
      a = a * m + k;
      b = b * m + k;
      c = c * m + k;
      d = d * m + k;
    }
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(d);
  }
  state.SetItemsProcessed(state.iterations() * kInner * 4);
}

// AVX2 + FMA (every machine this engine targets has them): 12 ymm chains, in registers
__attribute__((target("avx2,fma"))) void BM_ComputeWide(benchmark::State& state) {
  constexpr int kLanes = 48;
  alignas(64) double acc[kLanes];
  for (int j = 0; j < kLanes; ++j) acc[j] = 1.0 + 0.01 * j;
  const double m = 0.999999, k = 1e-7;
  constexpr int kInner = 1024;
  for (auto _ : state) {
    for (int i = 0; i < kInner; ++i) {
#pragma GCC unroll 48
      for (int j = 0; j < kLanes; ++j) acc[j] = acc[j] * m + k;
    }
    benchmark::DoNotOptimize(acc);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kInner * kLanes);
}

void BM_Stream(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0)) << 20 >> 3;  // range(0) MiB of doubles
  std::vector<double> x(n, 1.0);
  for (auto _ : state) {
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    for (std::size_t i = 0; i + 3 < n; i += 4) {
      s0 += x[i];
      s1 += x[i + 1];
      s2 += x[i + 2];
      s3 += x[i + 3];
    }
    benchmark::DoNotOptimize(s0 + s1 + s2 + s3);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(n * sizeof(double)));
}

void BM_PointerChase(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0)) << 20 >> 3;  // 8-byte cells
  // one random cycle through every cell (Sattolo), so the walk visits them all, unpredictably
  std::vector<std::uint64_t> next(n);
  std::iota(next.begin(), next.end(), 0);
  std::mt19937_64 rng(12345 + static_cast<unsigned>(state.thread_index()));
  for (std::size_t i = n - 1; i > 0; --i) {
    std::uniform_int_distribution<std::size_t> pick(0, i - 1);
    std::swap(next[i], next[pick(rng)]);
  }
  constexpr int kInner = 1 << 16;
  std::uint64_t at = 0;
  for (auto _ : state) {
    for (int i = 0; i < kInner; ++i) at = next[at];
    benchmark::DoNotOptimize(at);
  }
  state.SetItemsProcessed(state.iterations() * kInner);
}

}  // namespace

BENCHMARK(BM_Compute)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_ComputeWide)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_Stream)->Arg(256)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_PointerChase)->Arg(1)->Arg(256)->Threads(1)->Threads(2)->UseRealTime();

BENCHMARK_MAIN();
