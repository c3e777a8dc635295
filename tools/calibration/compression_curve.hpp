// A force-displacement record of one pellet in a uniaxial compression test (Texture Analyzer):
// read from CSV (displacement mm, force N, optional time s) or from the analyser's text export
// (header lines with the test settings and the pellet diameter, one column-header line with
// units, tab- or comma-separated). SI inside.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <dem/status.hpp>

namespace calibration {

struct CompressionCurve {
  std::string source;                ///< file name
  double diameter = 0;               ///< pellet diameter [m]; 0 if the file does not state it
  double test_speed = 0;             ///< platen speed [m/s]; 0 if not stated
  std::vector<double> displacement;  ///< platen travel [m], as recorded (toe not removed)
  std::vector<double> force;         ///< [N]
  std::vector<double> time;          ///< [s]; empty if not recorded
  std::vector<std::size_t> line;     ///< the file line of each sample (for messages)
};

/// Reads one file. Errors name the file and line: no data, a column without a unit or with an
/// unknown one, a missing force or displacement column, a non-number, a non-finite value.
/// Settings lines give their unit after the value (`Sample Diameter: 1.80 mm`) or in brackets
/// after the name (`Pellet diameter (mm): 1.199`, `Test speed [mm/s]: 0.05`).
dem::Result<CompressionCurve> read_compression_curve(const std::string& path);

/// The same on a record already in memory (`bytes`: the file's content; `name` stands for the
/// path in the CompressionCurve and in messages). Never reads a file: the fuzzing entry point.
dem::Result<CompressionCurve> parse_compression_curve(const std::string& bytes, const std::string& name);

/// Parses "<number> <unit>" into SI for a length (m, mm, um, µm, cm), force (N, mN, kN, g, kg as
/// force) or time (s, sec, ms, min), or returns false.
bool length_in_metres(const std::string& unit, double& scale);
bool force_in_newtons(const std::string& unit, double& scale);
bool time_in_seconds(const std::string& unit, double& scale);

}  // namespace calibration
