// 1, 2, 3 and 8 threads give the same state hash (hashed in stable-id order), on the reference
// path and on the best wide path: blocks are fixed data ranges and every sum runs in id order.
#include <cstdio>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "../../bench/scenes.hpp"

namespace dem::test {
namespace {

std::uint64_t run(int threads, KernelPath path, bool hatched = false, bool mesh = false) {
  // lets 3 and 8 threads really run on a 2-core machine
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 8);
  bench::DenseBedSpec spec;
  spec.particles = 5000;
  spec.threads = threads;
  spec.path = path;
  spec.hatched_plate = hatched;
  spec.mesh_plate = mesh;
  World w = bench::make_dense_bed(spec);
  const StepStatus s = w.advance_steps(600);
  EXPECT_TRUE(s.ok()) << s.status.message;
  return w.state_hash();
}

TEST(Determinism, ThreadCountDoesNotChangeABit) {
  for (KernelPath path : {KernelPath::reference, KernelPath::automatic}) {
    const std::uint64_t one = run(1, path);
    for (int threads : {2, 3, 8}) {
      const std::uint64_t h = run(threads, path);
      EXPECT_EQ(h, one) << threads << " threads, path " << static_cast<int>(path);
    }
    std::printf("[determinism] path %d: hash %016llx for 1, 2, 3 and 8 threads\n", static_cast<int>(path),
                static_cast<unsigned long long>(one));
  }
}

TEST(Determinism, ThreadCountDoesNotChangeABitOnAHatchedPlate) {
  const std::uint64_t one = run(1, KernelPath::automatic, true);
  for (int threads : {2, 3, 8}) EXPECT_EQ(run(threads, KernelPath::automatic, true), one) << threads << " threads";
}

TEST(Determinism, ThreadCountDoesNotChangeABitOnAnStlPlate) {
  const std::uint64_t one = run(1, KernelPath::automatic, false, true);
  for (int threads : {2, 3, 8})
    EXPECT_EQ(run(threads, KernelPath::automatic, false, true), one) << threads << " threads";
}

}  // namespace
}  // namespace dem::test
