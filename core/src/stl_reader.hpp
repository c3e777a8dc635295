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
};

/// Reads `path`; coordinates are multiplied by `scale` (e.g. 1e-3 for a file in mm). Errors name
/// the file and, for ASCII, the line.
Result<TriangleMesh> read_stl(const std::string& path, double scale);
/// The same from bytes already in memory (`name` is used in messages).
Result<TriangleMesh> parse_stl(const std::string& bytes, const std::string& name, double scale);

}  // namespace dem::detail
