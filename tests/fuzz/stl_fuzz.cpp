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
