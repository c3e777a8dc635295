// Every compiled ISA the CPU has gives the reference path's bits: same state hash after 1,000
// steps of a dense random packing of 5,000 pellets with walls (a rotating plate, the cylinder,
// a lid), and the same contacts.
#include <cstdlib>
#include <cstdio>

#include <gtest/gtest.h>

#include "../../bench/scenes.hpp"
#include "kernel_table.hpp"

namespace dem::test {
namespace {

struct Outcome {
  std::uint64_t hash;
  std::size_t contacts;
  std::string path;
};

Outcome run(KernelPath path, std::size_t particles, std::uint64_t steps, bool hatched = false, bool mesh = false,
            bool hooke = false) {
  bench::DenseBedSpec spec;
  spec.hooke = hooke;
  spec.particles = particles;
  spec.path = path;
  spec.hatched_plate = hatched;
  spec.mesh_plate = mesh;
  World w = bench::make_dense_bed(spec);
  const StepStatus s = w.advance_steps(steps);
  EXPECT_TRUE(s.ok()) << s.status.message;
  return {w.state_hash(), w.contacts().size(), w.kernel_path_name()};
}

std::size_t oracle_particles() {  // smaller under emulation (the qemu ctest sets this)
  const char* env = std::getenv("DEM_ORACLE_PARTICLES");
  return env ? static_cast<std::size_t>(std::atol(env)) : 5000;
}
std::uint64_t oracle_steps() {
  const char* env = std::getenv("DEM_ORACLE_STEPS");
  return env ? static_cast<std::uint64_t>(std::atol(env)) : 1000;
}

class Oracle : public ::testing::TestWithParam<std::pair<KernelPath, kernels::Isa>> {};

TEST_P(Oracle, WidePathGivesTheReferenceBits) {
  const auto [path, isa] = GetParam();
  if (static_cast<int>(isa) > static_cast<int>(kernels::best_supported_isa()))
    GTEST_SKIP() << kernels::isa_name(isa) << " is not supported by this CPU";
  const Outcome ref = run(KernelPath::reference, oracle_particles(), oracle_steps());
  const Outcome wide = run(path, oracle_particles(), oracle_steps());
  ASSERT_EQ(wide.path, kernels::isa_name(isa));
  EXPECT_GT(ref.contacts, oracle_particles() / 20);  // a bed with real contacts, not a gas
  EXPECT_EQ(wide.contacts, ref.contacts);
  EXPECT_EQ(wide.hash, ref.hash) << wide.path << " differs from the reference";
  std::printf("[oracle] %s: hash %016llx, %zu contacts\n", wide.path.c_str(),
              static_cast<unsigned long long>(wide.hash), wide.contacts);
}

TEST_P(Oracle, WidePathGivesTheReferenceBitsOnAHatchedPlate) {
  const auto [path, isa] = GetParam();
  if (static_cast<int>(isa) > static_cast<int>(kernels::best_supported_isa()))
    GTEST_SKIP() << kernels::isa_name(isa) << " is not supported by this CPU";
  const Outcome ref = run(KernelPath::reference, oracle_particles() / 2, oracle_steps(), true);
  const Outcome wide = run(path, oracle_particles() / 2, oracle_steps(), true);
  EXPECT_EQ(wide.contacts, ref.contacts);
  EXPECT_EQ(wide.hash, ref.hash) << wide.path << " differs from the reference on the hatched plate";
}

TEST_P(Oracle, WidePathGivesTheReferenceBitsOnAnStlPlate) {
  const auto [path, isa] = GetParam();
  if (static_cast<int>(isa) > static_cast<int>(kernels::best_supported_isa()))
    GTEST_SKIP() << kernels::isa_name(isa) << " is not supported by this CPU";
  const Outcome ref = run(KernelPath::reference, oracle_particles() / 2, oracle_steps(), false, true);
  const Outcome wide = run(path, oracle_particles() / 2, oracle_steps(), false, true);
  EXPECT_EQ(wide.contacts, ref.contacts);
  EXPECT_EQ(wide.hash, ref.hash) << wide.path << " differs from the reference on the mesh plate";
}

TEST_P(Oracle, WidePathGivesTheReferenceBitsWithTheHookeLaw) {
  const auto [path, isa] = GetParam();
  if (static_cast<int>(isa) > static_cast<int>(kernels::best_supported_isa()))
    GTEST_SKIP() << kernels::isa_name(isa) << " is not supported by this CPU";
  const Outcome ref = run(KernelPath::reference, oracle_particles() / 2, oracle_steps(), true, false, true);
  const Outcome wide = run(path, oracle_particles() / 2, oracle_steps(), true, false, true);
  EXPECT_GT(ref.contacts, oracle_particles() / 40);
  EXPECT_EQ(wide.contacts, ref.contacts);
  EXPECT_EQ(wide.hash, ref.hash) << wide.path << " differs from the reference with the hooke law";
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, Oracle,
                         ::testing::Values(std::pair{KernelPath::sse2, kernels::Isa::sse2},
                                           std::pair{KernelPath::avx2, kernels::Isa::avx2},
                                           std::pair{KernelPath::avx512, kernels::Isa::avx512}),
                         [](const auto& info) { return std::string(kernels::isa_name(info.param.second)); });

}  // namespace
}  // namespace dem::test
