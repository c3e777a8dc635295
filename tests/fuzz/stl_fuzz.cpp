// The STL reader (ASCII and binary) and, for what it accepts, the mesh wall built from it
// (patches across flat and convex edges, binning) in a world with one material.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <dem/dem.hpp>

#include "fuzz_util.hpp"
#include "stl_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  auto mesh = dem::detail::parse_stl(bytes, "fuzz.stl", 1e-3);
  if (!mesh.ok()) return 0;
  const dem::detail::TriangleMesh& m = *mesh;
  DEM_FUZZ_CHECK(!m.triangles.empty(), "an accepted mesh has triangles");
  for (const auto& t : m.triangles)
    for (std::uint32_t v : t) DEM_FUZZ_CHECK(v < m.vertices.size(), "vertex index out of range");
  if (m.triangles.size() > 512) return 0;  // keep an execution short
  // Known, reported (README.md): MeshBody bins triangles on a grid of up to 257^3 cells (cells of the
  // median longest edge) and visits every cell of each triangle's bounding box, so a few large
  // triangles among tiny ones take seconds to minutes. Such meshes stop after the reader here.
  {
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = hi[k] = m.vertices[0][k];
    for (const auto& v : m.vertices)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
    const double span = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-9});
    std::vector<double> longest;
    for (const auto& t : m.triangles) {
      double l = 0;
      for (int e = 0; e < 3; ++e) {
        const auto &a = m.vertices[t[e]], &b = m.vertices[t[(e + 1) % 3]];
        l = std::max(l, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
      }
      longest.push_back(l);
    }
    std::nth_element(longest.begin(), longest.begin() + static_cast<std::ptrdiff_t>(longest.size() / 2), longest.end());
    const double cell = std::max(span / 256.0, longest[longest.size() / 2]);
    double visits = 0;
    for (const auto& t : m.triangles) {
      double box = 1;
      for (int k = 0; k < 3; ++k) {
        double a = m.vertices[t[0]][k], b = a;
        for (std::uint32_t v : t) a = std::min(a, m.vertices[v][k]), b = std::max(b, m.vertices[v][k]);
        box *= std::floor((b - lo[k]) / cell) - std::floor((a - lo[k]) / cell) + 1;
      }
      visits += box;
    }
    if (visits > 2e5) return 0;
  }
  std::vector<dem::Vec3> vertices;
  for (const auto& v : m.vertices) vertices.push_back({v[0], v[1], v[2]});
  std::vector<std::uint32_t> triangles;
  for (const auto& t : m.triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  dem::WorldConfig wc;
  wc.thread_count = 1;
  auto w = dem::World::create(wc);
  if (!w.ok()) return 0;
  dem::MaterialDef mat;
  auto mid = w->add_material(mat);
  if (!mid.ok()) return 0;
  dem::MeshWallDef d;
  d.vertices = vertices.data();
  d.vertex_count = vertices.size();
  d.triangles = triangles.data();
  d.triangle_count = m.triangles.size();
  d.angular_velocity = 1.0;
  d.material = *mid;
  (void)w->add_mesh_wall(d);
  return 0;
}
