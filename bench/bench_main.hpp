// main() for the benchmark binaries: records the machine and the build with every result.
#pragma once
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include <dem/dem.hpp>

namespace dem::bench {
inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}
}  // namespace dem::bench

#define DEM_BENCHMARK_MAIN()                                           \
  int main(int argc, char** argv) {                                    \
    benchmark::AddCustomContext("dem_build_info", dem::build_info());  \
    benchmark::AddCustomContext("cpu_model", dem::bench::cpu_model()); \
    benchmark::AddCustomContext("dem_commit", DEM_GIT_COMMIT);         \
    benchmark::Initialize(&argc, argv);                                \
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;  \
    benchmark::RunSpecifiedBenchmarks();                               \
    benchmark::Shutdown();                                             \
    return 0;                                                          \
  }
