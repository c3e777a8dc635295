// The kernel path a world runs (config.hpp KernelPath, README "Kernel paths"): `automatic` takes
// DEM_ISA (reference | sse2 | avx2 | avx512; unset or empty: the CPU's best), an explicit
// WorldConfig::kernel_path wins over DEM_ISA, and either is clamped to what the CPU has; an
// unknown DEM_ISA is an error naming it. What the CPU has is read here with CPUID and XGETBV
// directly (not through the engine's __builtin_cpu_supports), so the expected path is
// independent of the dispatch code. On this machine (AVX-512) nothing is clamped; the qemu
// Haswell run (tests/CMakeLists.txt, Oracle.NoAvx512LeakUnderQemuHaswell) runs this test on an
// AVX2-only CPU, where avx512 must come back as avx2.
#include <cpuid.h>

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include <dem/dem.hpp>

namespace dem::test {
namespace {

const char* const kNames[] = {"reference", "sse2", "avx2", "avx512"};

/// The best of kNames this CPU and OS support, from CPUID leaves 1 and 7 and XCR0.
int best_from_cpuid() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (!__get_cpuid(1, &a, &b, &c, &d)) return 0;
  const bool sse2 = d & (1u << 26), fma = c & (1u << 12), osxsave = c & (1u << 27), avx = c & (1u << 28);
  if (!sse2) return 0;
  unsigned long long xcr0 = 0;
  if (osxsave) {
    unsigned lo = 0, hi = 0;
    __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
    xcr0 = (static_cast<unsigned long long>(hi) << 32) | lo;
  }
  const bool ymm_state = (xcr0 & 0x6) == 0x6, zmm_state = (xcr0 & 0xe6) == 0xe6;
  unsigned b7 = 0;
  if (__get_cpuid_max(0, nullptr) >= 7) __cpuid_count(7, 0, a, b7, c, d);
  const bool avx2 = b7 & (1u << 5);
  const bool avx512 = (b7 & (1u << 16)) && (b7 & (1u << 17)) && (b7 & (1u << 28)) && (b7 & (1u << 30)) &&
                      (b7 & (1u << 31));  // F, DQ, CD, BW, VL
  if (avx && avx2 && avx512 && zmm_state) return 3;
  if (avx && avx2 && fma && ymm_state) return 2;
  return 1;
}

struct ScopedIsa {  // sets DEM_ISA for one scope (nullptr: unset)
  explicit ScopedIsa(const char* value) {
    if (value)
      ::setenv("DEM_ISA", value, 1);
    else
      ::unsetenv("DEM_ISA");
  }
  ~ScopedIsa() { ::unsetenv("DEM_ISA"); }
};

std::string path_of(KernelPath path = KernelPath::automatic) {
  WorldConfig cfg;
  cfg.kernel_path = path;
  const Result<World> w = World::create(cfg);
  EXPECT_TRUE(w.ok()) << w.status().message;
  return w.ok() ? w->kernel_path_name() : "error";
}

TEST(KernelPath, DemIsaChoosesTheAutomaticPathClampedToTheCpu) {
  const int best = best_from_cpuid();
  std::printf("[kernel path] CPUID: up to %s\n", kNames[best]);
  {
    ScopedIsa unset(nullptr);
    EXPECT_EQ(path_of(), kNames[best]);
    EXPECT_NE(build_info().find(std::string("CPU supports up to: ") + kNames[best]), std::string::npos);
    EXPECT_NE(build_info().find("DEM_ISA=(unset)"), std::string::npos) << build_info();
  }
  {
    ScopedIsa empty("");
    EXPECT_EQ(path_of(), kNames[best]);  // an empty value counts as unset
  }
  for (int want = 0; want < 4; ++want) {
    ScopedIsa isa(kNames[want]);
    EXPECT_EQ(path_of(), kNames[std::min(want, best)]) << "DEM_ISA=" << kNames[want];
    EXPECT_NE(build_info().find(std::string("DEM_ISA=") + kNames[want]), std::string::npos) << build_info();
  }
}

TEST(KernelPath, AnExplicitPathWinsOverDemIsaAndIsClampedToTheCpu) {
  const int best = best_from_cpuid();
  const KernelPath paths[] = {KernelPath::reference, KernelPath::sse2, KernelPath::avx2, KernelPath::avx512};
  for (const char* env : {static_cast<const char*>(nullptr), "reference", "avx512"}) {
    ScopedIsa isa(env);
    for (int want = 0; want < 4; ++want)
      EXPECT_EQ(path_of(paths[want]), kNames[std::min(want, best)])
          << "kernel_path " << kNames[want] << ", DEM_ISA=" << (env ? env : "(unset)");
  }
}

TEST(KernelPath, AnUnknownDemIsaIsAnErrorNamingIt) {
  ScopedIsa isa("avx1024");
  const Result<World> w = World::create({});
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.status().code, StatusCode::invalid_parameter);
  EXPECT_NE(w.status().message.find("'DEM_ISA' = 'avx1024'"), std::string::npos) << w.status().message;
  EXPECT_NE(w.status().message.find("reference, sse2, avx2, avx512"), std::string::npos) << w.status().message;
  WorldConfig explicit_path;  // not read when the path is chosen explicitly
  explicit_path.kernel_path = KernelPath::reference;
  EXPECT_TRUE(World::create(explicit_path).ok());
}

}  // namespace
}  // namespace dem::test
