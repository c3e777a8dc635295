// The STL reader on bad and borderline files: zero-area triangles, coordinates out of range,
// binary files whose header begins with "solid", a header without a count. Bytes go straight to
// dem::detail::parse_stl; the expected facts come from the STL format (80-byte header, uint32
// count, 50 bytes per triangle) and from hand-made geometry.
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <dem/dem.hpp>

#include "stl_reader.hpp"

namespace dem::test {
namespace {

using Tri = std::array<std::array<float, 3>, 3>;

/// A binary STL: `header` padded to 80 bytes, the count, then each triangle (zero normal).
std::string binary_stl(const std::string& header, const std::vector<Tri>& tris) {
  std::string b = header;
  b.resize(80, ' ');
  const auto n = static_cast<std::uint32_t>(tris.size());
  b.append(reinterpret_cast<const char*>(&n), 4);
  for (const Tri& t : tris) {
    const float zero[3] = {0, 0, 0};
    b.append(reinterpret_cast<const char*>(zero), 12);
    for (const auto& v : t) b.append(reinterpret_cast<const char*>(v.data()), 12);
    b.append(2, '\0');
  }
  return b;
}

std::string facet(const char* a, const char* b, const char* c) {
  return std::string("facet normal 0 0 1\n outer loop\n  vertex ") + a + "\n  vertex " + b + "\n  vertex " + c +
         "\n endloop\nendfacet\n";
}

const Tri kUnitTriangle = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};

Result<detail::TriangleMesh> parse(const std::string& bytes, double scale = 1.0) {
  return detail::parse_stl(bytes, "t.stl", scale);
}

void expect_error(const std::string& bytes, const std::string& phrase, double scale = 1.0) {
  const auto r = parse(bytes, scale);
  ASSERT_FALSE(r.ok()) << "accepted; expected an error with '" << phrase << "'";
  EXPECT_EQ(r.status().code, StatusCode::invalid_parameter);
  EXPECT_NE(r.status().message.find("t.stl"), std::string::npos) << r.status().message;
  EXPECT_NE(r.status().message.find(phrase), std::string::npos) << r.status().message;
}

TEST(StlReader, OnlyZeroAreaTrianglesIsAnError) {
  // collinear vertices, and a triangle with a repeated vertex: both have zero area
  const std::string ascii =
      "solid flat\n" + facet("0 0 0", "1 1 1", "2 2 2") + facet("0 0 0", "0 0 0", "1 0 0") + "endsolid flat\n";
  expect_error(ascii, "all 2 triangles have zero area");
  expect_error(binary_stl("bin", {{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}}}), "all 1 triangles have zero area");
}

TEST(StlReader, ZeroAreaTrianglesAreDroppedAndCounted) {
  const std::string ascii = "solid mixed\n" + facet("0 0 0", "1 0 0", "0 1 0") + facet("0 0 0", "1 0 0", "3 0 0") +
                            facet("1 0 0", "1 1 0", "0 1 0") + "endsolid mixed\n";
  const auto r = parse(ascii);
  ASSERT_TRUE(r.ok()) << r.status().message;
  EXPECT_EQ(r->triangles.size(), 2u);
  EXPECT_EQ(r->dropped_degenerate, 1u);
  EXPECT_EQ(r->vertices.size(), 4u);  // the dropped triangle's lone vertex (3, 0, 0) is not kept
  const auto b = parse(binary_stl("bin", {kUnitTriangle, {{{5, 5, 5}, {5, 5, 5}, {5, 5, 5}}}}));
  ASSERT_TRUE(b.ok()) << b.status().message;
  EXPECT_EQ(b->triangles.size(), 1u);
  EXPECT_EQ(b->dropped_degenerate, 1u);
}

TEST(StlReader, AMeshWallFromAFileWithZeroAreaTrianglesWarnsWithTheCounts) {
  const std::string path = ::testing::TempDir() + "dem_with_slivers.stl";
  {
    std::ofstream f(path, std::ios::binary);
    f << binary_stl("solid slivers", {kUnitTriangle, {{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}}, kUnitTriangle});
  }
  std::vector<std::string> logged;
  WorldConfig c;
  c.log = [&](LogLevel level, std::string_view text) {
    if (level == LogLevel::warning) logged.emplace_back(text);
  };
  auto w = World::create(c);
  ASSERT_TRUE(w.ok());
  const auto m = w->add_material({});
  ASSERT_TRUE(m.ok());
  MeshWallDef d;
  d.stl_path = path.c_str();
  d.material = *m;
  ASSERT_TRUE(w->add_mesh_wall(d).ok());
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_NE(logged[0].find("dem_with_slivers.stl': 1 zero-area triangles dropped (2 kept)"), std::string::npos)
      << logged[0];
  EXPECT_EQ(w->warnings(), logged);
}

TEST(StlReader, HugeOrNonFiniteCoordinatesNameTheTriangle) {
  // 1e300 is finite as a double but no plate is 1e300 m wide: refused, naming triangle 1 (from 0)
  const std::string huge =
      "solid s\n" + facet("0 0 0", "1 0 0", "0 1 0") + facet("0 0 0", "1e300 0 0", "0 1 0") + "endsolid s\n";
  expect_error(huge, "line 12: triangle 1: vertex coordinate x = 1.0000000000000001e+300 m");
  expect_error(huge, "beyond 1e6 m");
  // the limit applies after the scale: 2e9 mm = 2e6 m is refused, 5e8 mm = 5e5 m is not
  const std::string mm = "solid s\n" + facet("0 0 0", "2e9 0 0", "0 1 0") + "endsolid s\n";
  expect_error(mm, "triangle 0", 1e-3);
  const std::string fine = "solid s\n" + facet("0 0 0", "5e8 0 0", "0 1 0") + "endsolid s\n";
  EXPECT_TRUE(parse(fine, 1e-3).ok());
  // binary: a float infinity and the largest float (3.4e38 m)
  const float inf = std::numeric_limits<float>::infinity(), big = std::numeric_limits<float>::max();
  expect_error(binary_stl("b", {kUnitTriangle, {{{0, 0, 0}, {0, inf, 0}, {0, 0, 1}}}}),
               "triangle 1, vertex 1: vertex coordinate y = inf m after the scale is not finite");
  expect_error(binary_stl("b", {{{{0, 0, big}, {1, 0, 0}, {0, 1, 0}}}}), "triangle 0, vertex 0: vertex coordinate z");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expect_error(binary_stl("b", {{{{0, 0, 0}, {1, 0, 0}, {nan, 1, 0}}}}), "triangle 0, vertex 2");
}

TEST(StlReader, BinaryWithASolidHeaderIsReadAsBinaryWhenTheSizeMatches) {
  const std::string b =
      binary_stl("solid exported by a CAD tool", {kUnitTriangle, {{{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}});
  ASSERT_EQ(b.size(), 84u + 2u * 50u);
  const auto r = parse(b);
  ASSERT_TRUE(r.ok()) << r.status().message;
  EXPECT_EQ(r->triangles.size(), 2u);
  EXPECT_EQ(r->vertices.size(), 4u);
  EXPECT_EQ(r->vertices[1][0], 1.0);  // (1, 0, 0): merged in first-seen order
  // one byte short: named as a binary file of inconsistent size, with the sizes, not as bad text
  expect_error(b.substr(0, b.size() - 1),
               "binary STL of inconsistent size (its header begins with 'solid'): 183 bytes, but its count of 2 "
               "triangles needs 84 + 50 * 2 = 184 bytes");
}

TEST(StlReader, AHeaderWithoutCountIsNamedAsSuch) {
  expect_error(std::string(80, ' '), "binary STL header without a triangle count (80 bytes");
  expect_error(std::string(82, '\0'), "binary STL header without a triangle count (82 bytes");
  std::string solid_header = "solid part";
  solid_header.resize(80, '\0');
  expect_error(solid_header, "binary STL header without a triangle count (80 bytes");
  // 80 bytes of pure text starting with "solid" may also be a truncated ASCII file: both are said
  std::string text_header = "solid part";
  text_header.resize(80, ' ');
  expect_error(text_header, "binary STL header without a triangle count (80 bytes");
  expect_error(text_header, "or an ASCII STL: no 'endsolid'");
  expect_error(std::string(40, '\0'), "too short for a binary STL (40 bytes");
  // a full header and a count of zero triangles
  expect_error(binary_stl("empty", {}), "no triangles");
}

}  // namespace
}  // namespace dem::test
