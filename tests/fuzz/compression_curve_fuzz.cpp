// The compression-test record reader (CSV or the Texture Analyzer's text export, through a
// temporary file). Properties: an accepted record has >= 10 finite samples, one file line each,
// times for all samples or none, a finite diameter (>= 0) and speed.
#include <cmath>
#include <string>

#include "compression_curve.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = dem::fuzz::write_temp(data, size, ".csv");
  auto curve = calibration::read_compression_curve(path);
  if (!curve.ok()) return 0;
  const calibration::CompressionCurve& c = *curve;
  DEM_FUZZ_CHECK(c.force.size() >= 10, "at least 10 samples");
  DEM_FUZZ_CHECK(c.displacement.size() == c.force.size() && c.line.size() == c.force.size(), "one of each per sample");
  DEM_FUZZ_CHECK(c.time.empty() || c.time.size() == c.force.size(), "times for all samples or none");
  for (std::size_t i = 0; i < c.force.size(); ++i)
    DEM_FUZZ_CHECK(
        std::isfinite(c.force[i]) && std::isfinite(c.displacement[i]) && (c.time.empty() || std::isfinite(c.time[i])),
        "finite samples");
  DEM_FUZZ_CHECK(c.diameter >= 0 && std::isfinite(c.diameter) && std::isfinite(c.test_speed),
                 "finite diameter and speed");
  return 0;
}
