// STL reader: ASCII and binary, vertices merged where their coordinates are identical.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/status.hpp"

namespace dem::detail {

struct TriangleMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::size_t dropped_degenerate = 0;  ///< zero-area triangles of the file, left out
};

/// Coordinates beyond this, after the scale, are refused (a unit error or a corrupt file) [m].
inline constexpr double kStlMaxCoordinate = 1e6;

/// Reads `path`; coordinates are multiplied by `scale` (e.g. 1e-3 for a file in mm). Binary when
/// the size is 84 + 50 n for the count n at byte 80 (even if the header begins with "solid"),
/// else ASCII. Zero-area triangles are dropped and counted; none left is an error, as is a
/// non-finite coordinate or one beyond kStlMaxCoordinate after the scale (naming the triangle).
/// Errors name the file and, for ASCII, the line.
Result<TriangleMesh> read_stl(const std::string& path, double scale);
/// The same from bytes already in memory (`name` is used in messages).
Result<TriangleMesh> parse_stl(const std::string& bytes, const std::string& name, double scale);

}  // namespace dem::detail
