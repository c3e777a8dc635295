// Shared helpers of the fuzz targets (tests/fuzz/README.md). Every target defines
// LLVMFuzzerTestOneInput; under libFuzzer it is fuzzed, in every other build replay_main.cpp feeds it
// the committed regression inputs and seeds.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

namespace dem::fuzz {

/// A property the input broke: print and abort, so that libFuzzer keeps the input as a crash.
[[noreturn]] inline void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz property violated: %s\n%s\n", what, detail.c_str());
  std::fflush(stderr);
  std::abort();
}
#define DEM_FUZZ_CHECK(cond, detail)                 \
  do {                                               \
    if (!(cond)) ::dem::fuzz::fail(#cond, (detail)); \
  } while (0)

/// The readers that take a path get the input through a file of this process (one per target).
inline const std::string& temp_path(const char* suffix) {
  static const std::string path = [&] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/dem_fuzz_" + std::to_string(::getpid()) + suffix;
  }();
  return path;
}
inline const std::string& write_temp(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const std::string& path = temp_path(suffix);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  f.close();
  if (!f) fail("writing the temporary input", path);
  return path;
}

}  // namespace dem::fuzz
