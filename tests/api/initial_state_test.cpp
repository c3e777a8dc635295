// New spheres are checked once, before their first step: a centre behind a wall or outside the
// cylinder, coincident centres and overlaps deeper than config.max_initial_overlap_fraction of
// the smaller radius are errors naming the particle (or, with config.allow_initial_overlaps, one
// warning). The positions below are placed by hand against walls whose geometry is stated here.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

constexpr double kR = 0.15, kLid = 0.24;  // vessel radius and lid height [m]

struct Vessel {
  World world;
  MaterialId material;
  std::vector<std::string> logged;
};

/// The spheronizer's analytic vessel: floor disk (wall 0, z = 0, normal +z), cylinder (wall 1,
/// radius 0.15 m, 0.24 m high), lid (wall 2, z = 0.24 m, normal -z); or a hatched plate as wall 0.
std::unique_ptr<Vessel> vessel(bool allow = false, bool hatched = false, double fraction = 0.5) {
  auto v = std::make_unique<Vessel>(Vessel{must(World::create({})), {}, {}});
  WorldConfig c;
  c.allow_initial_overlaps = allow;
  c.max_initial_overlap_fraction = fraction;
  Vessel* raw = v.get();
  c.log = [raw](LogLevel level, std::string_view text) {
    if (level == LogLevel::warning) raw->logged.emplace_back(text);
  };
  v->world = must(World::create(c));
  MaterialDef m;
  m.density = kDensity;
  m.contact.k_load = kLoad;
  v->material = must(v->world.add_material(m));
  if (hatched) {
    HatchedPlateDef plate;  // groove floor at z = 0, 3 mm studs 1.5 mm high, a stud on the axis
    plate.radius = kR;
    plate.material = v->material;
    must(v->world.add_hatched_plate(plate));
  } else {
    must(v->world.add_disk_wall({{0, 0, 0}, {0, 0, 1}, kR, 0.0, {}, v->material}));
  }
  must(v->world.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, kR, kLid, 0.0, v->material}));
  must(v->world.add_disk_wall({{0, 0, kLid}, {0, 0, -1}, kR, 0.0, {}, v->material}));
  return v;
}

ParticleId sphere(Vessel& v, Vec3 x, double r = kRadius) {
  return must(v.world.add_sphere({x, r, {}, {}, v.material}));
}

/// advance_steps(1) must fail before any step, with an invalid_parameter naming every phrase.
void expect_refused(Vessel& v, const std::vector<std::string>& phrases) {
  const std::uint64_t step = v.world.step();
  const StepStatus s = v.world.advance_steps(1);
  ASSERT_FALSE(s.ok()) << "accepted";
  EXPECT_EQ(s.status.code, StatusCode::invalid_parameter);
  EXPECT_EQ(s.steps_done, 0u);
  EXPECT_EQ(v.world.step(), step);
  for (const std::string& p : phrases) EXPECT_NE(s.status.message.find(p), std::string::npos) << s.status.message;
  EXPECT_NE(s.status.message.find("config.allow_initial_overlaps"), std::string::npos) << s.status.message;
  const StepStatus again = v.world.advance_steps(1);  // the state is still refused, not run
  EXPECT_FALSE(again.ok());
  EXPECT_EQ(v.world.step(), step);
}

/// With allow_initial_overlaps the same state runs, with one warning naming every phrase.
void expect_warned(Vessel& v, const std::vector<std::string>& phrases) {
  const StepStatus s = v.world.advance_steps(2);
  ASSERT_TRUE(s.ok()) << s.status.message;
  EXPECT_EQ(s.steps_done, 2u);
  ASSERT_EQ(v.logged.size(), 1u);
  ASSERT_EQ(v.world.warnings().size(), 1u);
  EXPECT_EQ(v.world.warnings()[0], v.logged[0]);
  for (const std::string& p : phrases) EXPECT_NE(v.logged[0].find(p), std::string::npos) << v.logged[0];
}

TEST(InitialState, SphereBehindTheFloorDiskIsRefusedNamingIt) {
  for (bool allow : {false, true}) {
    auto v = vessel(allow);
    sphere(*v, {0.0, 0.0, 0.05});    // a valid one, id 0
    sphere(*v, {0.05, 0.0, -0.01});  // id 1: 10 mm below the floor, inside its radius
    const std::vector<std::string> what = {
        "particle id 1 at (0.05, 0, -0.01) m has its centre behind wall 0 "
        "(disk of radius 0.15 m) by 0.01 m"};
    if (allow) {
      expect_warned(*v, what);
    } else {
      expect_refused(*v, what);
      EXPECT_NE(v->world.advance_steps(1).status.message.find("1 problem "), std::string::npos);
    }
  }
}

TEST(InitialState, SphereOutsideTheCylinderIsRefusedNamingIt) {
  for (bool allow : {false, true}) {
    auto v = vessel(allow);
    sphere(*v, {0.2, 0.0, 0.1});  // inside the domain box, 50 mm outside the wall
    const std::vector<std::string> what = {
        "particle id 0 at (0.2, 0, 0.1) m has its centre outside wall 1 "
        "(cylinder of radius 0.15 m) by 0.05 m"};
    allow ? expect_warned(*v, what) : expect_refused(*v, what);
  }
}

TEST(InitialState, CoincidentSpheresAreRefusedNamingBoth) {
  for (bool allow : {false, true}) {
    auto v = vessel(allow);
    sphere(*v, {0.01, 0.02, 0.1});
    sphere(*v, {0.01, 0.02, 0.1});
    const std::vector<std::string> what = {
        "particle id 0 at (0.01, 0.02, 0.1) m has the same centre as particle id 1 at (0.01, 0.02, 0.1) m"};
    allow ? expect_warned(*v, what) : expect_refused(*v, what);
  }
}

TEST(InitialState, OverlapOf87PercentIsRefusedNamingBoth) {
  for (bool allow : {false, true}) {
    auto v = vessel(allow);
    sphere(*v, {0.0, 0.0, 0.1});
    sphere(*v, {2.0 * kRadius - 0.87 * kRadius, 0.0, 0.1});  // overlap 0.87 r = 1.74 mm
    const std::vector<std::string> what = {"particle id 0 at (0, 0, 0.1) m overlaps particle id 1",
                                           "by 0.00174 m = 0.87 of the smaller radius",
                                           "config.max_initial_overlap_fraction = 0.5"};
    allow ? expect_warned(*v, what) : expect_refused(*v, what);
  }
}

TEST(InitialState, DeepWallOverlapIsRefusedAndTheFractionIsTheHostsChoice) {
  {
    auto v = vessel();
    sphere(*v, {0.0, 0.0, 0.4 * kRadius});  // 0.6 r into the floor
    expect_refused(*v, {"particle id 0 at (0, 0, 0.0008) m overlaps wall 0 (disk) by 0.0012 m = 0.6 of its radius"});
  }
  {
    auto v = vessel(false, false, 0.7);  // the same sphere, a host allowing 0.7 r
    sphere(*v, {0.0, 0.0, 0.4 * kRadius});
    EXPECT_TRUE(v->world.advance_steps(1).ok());
    EXPECT_TRUE(v->logged.empty());
  }
  {
    auto v = vessel(false, false, 0.7);  // and 0.6 r between two spheres is within 0.7 too
    sphere(*v, {0.0, 0.0, 0.1});
    sphere(*v, {0.0, 1.4 * kRadius, 0.1});
    EXPECT_TRUE(v->world.advance_steps(1).ok());
  }
}

TEST(InitialState, SphereInsideAHatchedPlateStudIsRefused) {
  for (bool allow : {false, true}) {
    auto v = vessel(allow, true);
    // the stud on the axis spans |x|, |y| <= 1.5 mm, 0 <= z <= 1.5 mm: this centre is 0.5 mm
    // below its top, 1.3 mm inside its +x face
    sphere(*v, {0.0002, 0.0001, 0.001});
    sphere(*v, {0.05, 0.0, 0.0015 + 1.05 * kRadius});  // resting above the studs: valid
    const std::vector<std::string> what = {
        "particle id 0 at (0.0002, 0.0001, 0.001) m has its centre behind wall 0 "
        "(hatched plate, feature ",
        "by 0.0005 m"};
    if (allow) {
      expect_warned(*v, what);
    } else {
      expect_refused(*v, what);
      EXPECT_EQ(v->world.advance_steps(1).status.message.find("particle id 1"), std::string::npos);
    }
  }
}

TEST(InitialState, SphereBelowAPlateFloorAndBehindAMeshAreRefused) {
  {
    auto v = vessel(false, true);
    sphere(*v, {0.0025, 0.0025, -0.0005});  // under a groove crossing, 0.5 mm below the floor
    expect_refused(*v, {"particle id 0", "behind wall 0 (hatched plate, feature 0) by 0.0005 m"});
  }
  World w = must(World::create({}));
  const MaterialId m = must(w.add_material({}));
  const Vec3 vertices[4] = {{-0.1, -0.1, 0}, {0.1, -0.1, 0}, {0.1, 0.1, 0}, {-0.1, 0.1, 0}};
  const std::uint32_t triangles[6] = {0, 1, 2, 0, 2, 3};  // counter-clockwise from above: normal +z
  MeshWallDef mesh;
  mesh.vertices = vertices;
  mesh.vertex_count = 4;
  mesh.triangles = triangles;
  mesh.triangle_count = 2;
  mesh.material = m;
  must(w.add_mesh_wall(mesh));
  must(w.add_sphere({{0.02, 0.01, -0.001}, kRadius, {}, {}, m}));  // 1 mm below the square
  const StepStatus s = w.advance_steps(1);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status.message.find("particle id 0 at (0.02, 0.01, -0.001) m has its centre behind wall 0 (mesh, "
                                  "feature 0) by 0.001 m"),
            std::string::npos)
      << s.status.message;
  World above = must(World::create({}));
  const MaterialId m2 = must(above.add_material({}));
  mesh.material = m2;
  must(above.add_mesh_wall(mesh));
  must(above.add_sphere({{0.02, 0.01, 0.0015}, kRadius, {}, {}, m2}));  // 0.25 r into it from above: valid
  EXPECT_TRUE(above.advance_steps(1).ok());
}

TEST(InitialState, AValidFillIsAcceptedWithoutWarning) {
  for (bool hatched : {false, true}) {
    auto v = vessel(false, hatched);
    // a lattice with 5 % clearance from the floor (or the stud tops), the wall and each other,
    // plus a pair touching at 0.3 r: all valid
    const double a = 2.1 * kRadius, z0 = (hatched ? 0.0015 : 0.0) + 1.05 * kRadius;
    std::size_t n = 0;
    for (int k = 0; k < 3; ++k)
      for (int j = -20; j <= 20; ++j)
        for (int i = -20; i <= 20; ++i) {
          const double x = i * a, y = j * a;
          if (std::hypot(x, y) > kR - 1.05 * kRadius) continue;
          sphere(*v, {x, y, z0 + k * a});
          ++n;
        }
    sphere(*v, {0.0, 0.0, 0.2});
    sphere(*v, {0.0, 1.7 * kRadius, 0.2});
    const StepStatus s = v->world.advance_steps(5);
    EXPECT_TRUE(s.ok()) << s.status.message;
    EXPECT_EQ(s.steps_done, 5u);
    EXPECT_TRUE(v->logged.empty());
    EXPECT_TRUE(v->world.warnings().empty());
    EXPECT_EQ(v->world.particles().size(), n + 2);
  }
}

TEST(InitialState, SpheresAreCheckedOnceAndLaterOnesAgainstTheOldOnes) {
  auto v = vessel(true);
  sphere(*v, {0.0, 0.0, 0.1});
  sphere(*v, {0.0, 0.0, 0.1});  // coincident: accepted with a warning
  ASSERT_TRUE(v->world.advance_steps(1).ok());
  ASSERT_EQ(v->logged.size(), 1u);
  sphere(*v, {0.05, 0.05, 0.1});  // far from them: the old pair is not checked again
  ASSERT_TRUE(v->world.advance_steps(1).ok());
  EXPECT_EQ(v->logged.size(), 1u);

  auto strict = vessel();
  sphere(*strict, {0.0, 0.0, 0.1});
  ASSERT_TRUE(strict->world.advance_steps(1).ok());
  const double z = strict->world.particles().pos_z[0];
  sphere(*strict, {0.0, 1.2 * kRadius, z});  // a later sphere 0.8 r into the first (id 0)
  expect_refused(*strict, {"particle id 1", "overlaps particle id 0", "= 0.8 of the smaller radius"});
}

TEST(InitialState, FractionOutsideItsRangeIsNamed) {
  WorldConfig c;
  c.max_initial_overlap_fraction = 1.5;
  const Status s = World::create(c).status();
  EXPECT_EQ(s.code, StatusCode::invalid_parameter);
  EXPECT_NE(s.message.find("config.max_initial_overlap_fraction"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("[0, 1]"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace dem::test
