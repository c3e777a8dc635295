// Triangle meshes: the STL reader, patches as contacts, agreement with analytic walls and with
// the analytic cross-hatched plate, no tunnelling at rim speed.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <gtest/gtest.h>

#include "../../bench/scenes.hpp"
#include "../support/scenes.hpp"
#include "mesh_body.hpp"
#include "stl_reader.hpp"

namespace dem::test {
namespace {

constexpr const char* kCubeAscii = R"(solid cube
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 1 0
 endloop
endfacet
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 1 1 0
  vertex 1 0 0
 endloop
endfacet
endsolid cube
)";

std::string binary_of(const detail::TriangleMesh& m) {
  std::string b(80, ' ');
  const auto n = static_cast<std::uint32_t>(m.triangles.size());
  b.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    const float zero[3] = {0, 0, 0};
    b.append(reinterpret_cast<const char*>(zero), 12);
    for (std::uint32_t k : t) {
      const float v[3] = {static_cast<float>(m.vertices[k][0]), static_cast<float>(m.vertices[k][1]),
                          static_cast<float>(m.vertices[k][2])};
      b.append(reinterpret_cast<const char*>(v), 12);
    }
    b.append(2, '\0');
  }
  return b;
}

TEST(StlReader, AsciiAndBinaryGiveTheSameMergedMesh) {
  const auto ascii = detail::parse_stl(kCubeAscii, "cube.stl", 1e-3);
  ASSERT_TRUE(ascii.ok()) << ascii.status().message;
  EXPECT_EQ(ascii->triangles.size(), 2u);
  EXPECT_EQ(ascii->vertices.size(), 4u);  // shared vertices merged
  EXPECT_DOUBLE_EQ(ascii->vertices[2][0], 1e-3);
  const auto binary = detail::parse_stl(binary_of(*ascii), "cube.bin.stl", 1.0);
  ASSERT_TRUE(binary.ok()) << binary.status().message;
  EXPECT_EQ(binary->triangles, ascii->triangles);
  for (std::size_t i = 0; i < ascii->vertices.size(); ++i)
    for (int k = 0; k < 3; ++k)  // binary STL stores floats: 6e-8 relative
      EXPECT_NEAR(binary->vertices[i][k], ascii->vertices[i][k],
                  1.2e-7 * std::max(std::abs(ascii->vertices[i][k]), 1e-3));
}

TEST(StlReader, BadFilesAreNamedWithFileAndLine) {
  auto message = [](const std::string& bytes) { return detail::parse_stl(bytes, "bad.stl", 1.0).status().message; };
  EXPECT_NE(message("").find("bad.stl"), std::string::npos);
  EXPECT_NE(message("solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n endloop\n")
                .find("line 6: a facet needs exactly three vertices"),
            std::string::npos);
  EXPECT_NE(message("solid x\n  vortex 0 0 0\n").find("line 2: unknown keyword 'vortex'"), std::string::npos);
  EXPECT_NE(message("solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0\n").find("line 4: 'vertex' needs three"),
            std::string::npos);
  EXPECT_NE(message(std::string(kCubeAscii).substr(0, 120)).find("bad.stl"), std::string::npos);  // truncated
  std::string bin = binary_of(detail::parse_stl(kCubeAscii, "c", 1.0).value());
  bin.pop_back();
  EXPECT_NE(message("x" + bin).find("inconsistent size"), std::string::npos);
  EXPECT_FALSE(detail::read_stl("/nonexistent/plate.stl", 1.0).ok());
  EXPECT_NE(detail::read_stl("/nonexistent/plate.stl", 1.0).status().message.find("/nonexistent/plate.stl"),
            std::string::npos);
}

TEST(StlReader, MeshWallFromAFileInMillimetres) {
  const std::string path = ::testing::TempDir() + "dem_square_mm.stl";
  {
    std::ofstream f(path, std::ios::binary);
    f << binary_of(detail::parse_stl(kCubeAscii, "c", 1000.0).value());  // a 1 m square written in mm
  }
  World w = must(World::create({}));
  const MaterialId m = must(w.add_material({}));
  MeshWallDef d;
  d.stl_path = path.c_str();
  d.stl_scale = 1e-3;
  d.material = m;
  EXPECT_TRUE(w.add_mesh_wall(d).ok());
  d.stl_path = "/nonexistent.stl";
  const Status s = w.add_mesh_wall(d).status();
  EXPECT_EQ(s.code, StatusCode::invalid_parameter);
  EXPECT_NE(s.message.find("/nonexistent.stl"), std::string::npos);
  MeshWallDef none;
  none.material = m;
  EXPECT_NE(w.add_mesh_wall(none).status().message.find("mesh"), std::string::npos);
}

/// A flat square of side 2a at z = 0, n x n squares of two triangles each, normals +z.
bench::PlateMesh flat_square(double a, int n) {
  bench::PlateMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.push_back({-a + 2 * a * i / n, -a + 2 * a * j / n, 0.0});
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      m.triangles.insert(m.triangles.end(),
                         {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  return m;
}

MeshWallDef mesh_def(const bench::PlateMesh& m, MaterialId mat, double omega = 0.0) {
  MeshWallDef d;
  d.vertices = m.vertices.data();
  d.vertex_count = m.vertices.size();
  d.triangles = m.triangles.data();
  d.triangle_count = m.triangles.size() / 3;
  d.angular_velocity = omega;
  d.material = mat;
  return d;
}

struct Trajectory {
  std::vector<double> samples;
};

/// A world over the squares below: |x|, |y| < 0.2 m, -0.05 < z < 0.1 m.
World world_over_the_square() {
  WorldConfig cfg;
  cfg.domain_min = {-0.2, -0.2, -0.05};
  cfg.domain_max = {0.2, 0.2, 0.1};
  return must(World::create(cfg));
}

Trajectory roll(bool on_mesh) {
  World w = world_over_the_square();
  MaterialDef mat;
  mat.contact.restitution = 0.5;
  mat.contact.normal_damping_ratio = 0.3;
  const MaterialId m = must(w.add_material(mat));
  const bench::PlateMesh square = flat_square(0.1, 20);
  if (on_mesh)
    must(w.add_mesh_wall(mesh_def(square, m)).status());
  else
    must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, m}).status());
  must(w.add_sphere({{-0.05, -0.02, kRadius}, kRadius, {0.4, 0.15, 0.0}, {0, 0, 30.0}, m}).status());
  Trajectory t;
  for (int k = 0; k < 20; ++k) {
    must(w.advance(0.01).status);
    const ParticleView v = w.particles();
    t.samples.insert(t.samples.end(), {v.pos_x[0], v.pos_y[0], v.pos_z[0], v.vel_x[0], v.vel_y[0], v.omega_x[0]});
  }
  return t;
}

TEST(Mesh, SphereRollingAcrossSharedEdgesFollowsTheAnalyticPlane) {
  const Trajectory plane = roll(false), mesh = roll(true);
  double worst = 0;
  for (std::size_t i = 0; i < plane.samples.size(); ++i) {
    const double scale = std::max(std::abs(plane.samples[i]), 1e-3);
    worst = std::max(worst, std::abs(mesh.samples[i] - plane.samples[i]) / scale);
  }
  std::printf("[mesh] rolling over 800 triangles' shared edges: worst relative deviation %.2e\n", worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(Mesh, OffsetMovesTheMeshLikeAPlaneAtThatHeight) {
  // a sphere dropped on the flat square moved down 10 mm bounces and comes to rest exactly as on a
  // plane at z = -10 mm, and rests there (centre one radius above it, less the small gravity overlap)
  auto drop = [](bool on_mesh) {
    World w = world_over_the_square();
    MaterialDef mat;
    mat.contact.restitution = 0.5;
    const MaterialId m = must(w.add_material(mat));
    const bench::PlateMesh square = flat_square(0.1, 4);
    if (on_mesh) {
      MeshWallDef d = mesh_def(square, m);
      d.offset = {0.0, 0.0, -0.01};
      must(w.add_mesh_wall(d).status());
    } else {
      must(w.add_plane_wall({{0, 0, -0.01}, {0, 0, 1}, {}, m}).status());
    }
    must(w.add_sphere({{0.013, -0.021, 0.02}, kRadius, {}, {}, m}).status());
    must(w.advance(0.5).status);
    return w.particles().pos_z[0];
  };
  const double on_mesh = drop(true), on_plane = drop(false);
  EXPECT_NEAR(on_mesh, on_plane, 1e-12);
  EXPECT_NEAR(on_mesh, -0.01 + kRadius, 0.01 * kRadius);
  World w = must(World::create({}));
  const MaterialId m = must(w.add_material({}));
  const bench::PlateMesh square = flat_square(0.1, 2);
  MeshWallDef d = mesh_def(square, m);
  d.offset = {0.0, std::nan(""), 0.0};
  const Status s = w.add_mesh_wall(d).status();
  EXPECT_EQ(s.code, StatusCode::invalid_parameter);
  EXPECT_NE(s.message.find("mesh.offset"), std::string::npos);
}

TEST(Mesh, FlatTriangulatedSquareIsOnePatch) {
  const bench::PlateMesh square = flat_square(0.1, 20);
  detail::TriangleMesh m;
  for (const Vec3& v : square.vertices) m.vertices.push_back({v.x, v.y, v.z});
  for (std::size_t t = 0; t < square.triangles.size(); t += 3)
    m.triangles.push_back({square.triangles[t], square.triangles[t + 1], square.triangles[t + 2]});
  const double o[3] = {0, 0, 0}, ax[3] = {0, 0, 1};
  EXPECT_EQ(detail::MeshBody(m, o, ax, 0.0).patch_count(), 1u);
  // the plate mesh: one patch per stud plus the floor
  const bench::PlateMesh plate = bench::make_plate_mesh(0.03, 0.003, 0.002, 0.0015, 64, 0.0);
  detail::TriangleMesh pm;
  for (const Vec3& v : plate.vertices) pm.vertices.push_back({v.x, v.y, v.z});
  for (std::size_t t = 0; t < plate.triangles.size(); t += 3)
    pm.triangles.push_back({plate.triangles[t], plate.triangles[t + 1], plate.triangles[t + 2]});
  EXPECT_EQ(detail::MeshBody(pm, o, ax, 0.0).patch_count(), plate.studs + 1);
}

/// A closed cube of side 2h with inward normals (the particles are inside).
bench::PlateMesh inward_cube(double h) {
  bench::PlateMesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back({(k & 1) ? h : -h, (k & 2) ? h : -h, (k & 4) ? h : -h});
  // faces as quads (outward order), then reversed for inward normals
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) m.triangles.insert(m.triangles.end(), {q[0], q[2], q[1], q[0], q[3], q[2]});
  return m;
}

std::vector<double> bounce_in_box(bool mesh) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.domain_min = {-0.05, -0.05, -0.05};
  cfg.domain_max = {0.05, 0.05, 0.05};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.restitution = 0.5;
  mat.contact.friction = 0.3;
  const MaterialId m = must(w.add_material(mat));
  const double h = 0.02;
  if (mesh) {
    must(w.add_mesh_wall(mesh_def(inward_cube(h), m)).status());
  } else {
    add_box_of_planes(w, h, m);
  }
  // aimed at a corner: face, edge and corner contacts at once
  must(w.add_sphere({{0, 0, 0}, kRadius, {1.0, 0.9, 0.8}, {0, 0, 0}, m}).status());
  must(w.advance(0.05).status);
  const ParticleView v = w.particles();
  return {v.pos_x[0], v.pos_y[0], v.pos_z[0], v.vel_x[0], v.vel_y[0], v.vel_z[0], v.omega_x[0], v.omega_y[0]};
}

TEST(Mesh, MeshBoxAndAnalyticBoxGiveTheSameRebound) {
  const auto planes = bounce_in_box(false), mesh = bounce_in_box(true);
  for (std::size_t i = 0; i < planes.size(); ++i)
    EXPECT_NEAR(mesh[i], planes[i], 1e-9 * std::max(std::abs(planes[i]), 1e-3)) << i;
}

struct PlateWorld {
  World world;
  WallId wall;
};

PlateWorld plate_world(bool mesh, double omega, double k_load) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, -9.81};
  cfg.domain_min = {-0.05, -0.05, -0.02};
  cfg.domain_max = {0.05, 0.05, 0.1};
  cfg.allow_initial_overlaps = true;  // the side contact below starts 0.985 r into a stud, on purpose
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.k_load = k_load;
  mat.contact.friction = 0.5;
  const MaterialId m = must(w.add_material(mat));
  WallId id;
  if (mesh) {
    const bench::PlateMesh plate = bench::make_plate_mesh(0.04, 0.003, 0.002, 0.0015, 128, 0.0);
    id = must(w.add_mesh_wall(mesh_def(plate, m, omega)));
  } else {
    HatchedPlateDef d;
    d.radius = 0.04;
    d.angular_velocity = omega;
    d.material = m;
    id = must(w.add_hatched_plate(d));
  }
  return {std::move(w), id};
}

TEST(Mesh, StlAndAnalyticHatchedPlatesGiveTheSameContacts) {
  const double h = 0.0015, r = kRadius;
  const Vec3 places[] = {{0.0004, 0.0003, h + r - 2e-5},                        // on a stud
                         {0.0025, 0.0, h + std::sqrt(r * r - 1e-6) - 2e-5},     // over a groove
                         {0.0025, 0.0025, h + std::sqrt(r * r - 2e-6) - 2e-5},  // a crossing
                         {0.0015 + r - 3e-5, 0.0008, 0.0008}};                  // against a side
  for (const Vec3& at : places) {
    PlateWorld a = plate_world(false, 0.0, kLoad), m = plate_world(true, 0.0, kLoad);
    for (PlateWorld* pw : {&a, &m}) must(pw->world.add_sphere({at, r, {}, {}, MaterialId{0}}).status());
    must(a.world.advance_steps(1).status);
    must(m.world.advance_steps(1).status);
    const auto ca = a.world.contacts(), cm = m.world.contacts();
    ASSERT_EQ(ca.size(), cm.size());
    ASSERT_FALSE(ca.empty());
    Vec3 fa{}, fm{};
    for (const auto& c : ca)
      fa = {fa.x + c.normal_force * c.normal.x, fa.y + c.normal_force * c.normal.y, fa.z + c.normal_force * c.normal.z};
    for (const auto& c : cm)
      fm = {fm.x + c.normal_force * c.normal.x, fm.y + c.normal_force * c.normal.y, fm.z + c.normal_force * c.normal.z};
    const double scale = std::hypot(fa.x, fa.y, fa.z);
    EXPECT_NEAR(fm.x, fa.x, 1e-9 * scale);
    EXPECT_NEAR(fm.y, fa.y, 1e-9 * scale);
    EXPECT_NEAR(fm.z, fa.z, 1e-9 * scale);
    std::printf("[mesh] %zu contacts at (%.2f, %.2f, %.2f) mm: |F| = %.6e N, mesh - analytic = %.1e N\n", ca.size(),
                1e3 * at.x, 1e3 * at.y, 1e3 * at.z, scale, std::hypot(fm.x - fa.x, fm.y - fa.y, fm.z - fa.z));
  }
}

TEST(Mesh, ParticleThrownAcrossTheRotatingPlateFollowsTheAnalyticPlate) {
  std::vector<double> end[2];
  for (int mesh = 0; mesh < 2; ++mesh) {
    PlateWorld pw = plate_world(mesh == 1, 20.0, kLoad);
    must(pw.world.add_sphere({{-0.012, 0.003, 0.006}, kRadius, {0.5, 0.1, -0.2}, {}, MaterialId{0}}).status());
    std::uint64_t contacts = 0;
    pw.world.add_observer({1, nullptr, [&](const World&, std::span<const ContactEvent> ev) { contacts += ev.size(); }});
    must(pw.world.advance(0.05).status);
    const ParticleView v = pw.world.particles();
    end[mesh] = {v.pos_x[0], v.pos_y[0], v.pos_z[0], v.vel_x[0], v.vel_y[0], v.vel_z[0]};
    EXPECT_GT(contacts, 4u);
  }
  double worst = 0;
  for (std::size_t i = 0; i < end[0].size(); ++i)
    worst = std::max(worst, std::abs(end[1][i] - end[0][i]) / std::max(std::abs(end[0][i]), 1e-3));
  std::printf("[mesh] thrown across the rotating plate for 0.05 s: worst relative deviation %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(Mesh, RimSpeedImpactOnAStudEdgeOfTheMeshDoesNotTunnel) {
  for (const Vec3& vel : {Vec3{0, 0, -15.7}, Vec3{15.7, 0, 0}}) {
    PlateWorld pw = plate_world(true, 0.0, 10 * kLoad);
    const Vec3 at = vel.z != 0 ? Vec3{0.0015, 0, 0.0015 + kRadius + 1e-4} : Vec3{-0.0035 + 1e-4, 0, 0.00075 + kRadius};
    must(pw.world.add_sphere({at, kRadius, vel, {}, MaterialId{0}}).status());
    must(pw.world.advance(0.002).status);  // the impact is over well within this
    EXPECT_EQ(pw.world.overlap_statistics().tunnelled_contacts, 0u);
    ASSERT_EQ(pw.world.lost_particles().size(), 0u);
    const ParticleView v = pw.world.particles();
    // a 2 mm sphere meets a 1.5 mm stud at its top edge: thrown back up or over it, never through
    EXPECT_GT(v.pos_z[0], vel.z != 0 ? 0.0015 + kRadius : kRadius * 0.5);
  }
}

}  // namespace
}  // namespace dem::test
