// Every validated parameter is rejected with a message naming it (and its allowed range).
#include <functional>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

void expect_rejected(const Status& s, const std::string& name) {
  EXPECT_EQ(s.code, StatusCode::invalid_parameter) << name;
  EXPECT_NE(s.message.find(name), std::string::npos) << "message '" << s.message << "' does not name " << name;
}

TEST(BadInput, WorldConfigParametersAreNamed) {
  const std::vector<std::pair<std::string, std::function<void(WorldConfig&)>>> cases = {
      {"config.domain_min.x", [](WorldConfig& c) { c.domain_min.x = NAN; }},
      {"config.domain_max.z", [](WorldConfig& c) { c.domain_max.z = c.domain_min.z; }},
      {"config.gravity.y", [](WorldConfig& c) { c.gravity.y = INFINITY; }},
      {"config.time_step", [](WorldConfig& c) { c.time_step = -1e-6; }},
      {"config.steps_per_quarter_period", [](WorldConfig& c) { c.steps_per_quarter_period = 2.0; }},
      {"config.skin", [](WorldConfig& c) { c.skin = 5.0; }},
      {"config.interaction_range", [](WorldConfig& c) { c.interaction_range = -1.0; }},
      {"config.thread_count", [](WorldConfig& c) { c.thread_count = 0; }},
  };
  for (const auto& [name, mutate] : cases) {
    WorldConfig c;
    mutate(c);
    expect_rejected(World::create(c).status(), name);
  }
}

TEST(BadInput, MaterialParametersAreNamedWithRange) {
  const std::vector<std::pair<std::string, std::function<void(MaterialDef&)>>> cases = {
      {"material.density", [](MaterialDef& m) { m.density = 0; }},
      {"material.contact.k_load", [](MaterialDef& m) { m.contact.k_load = -5; }},
      {"material.contact.restitution", [](MaterialDef& m) { m.contact.restitution = 1.5; }},
      {"material.contact.friction", [](MaterialDef& m) { m.contact.friction = -0.1; }},
      {"material.contact.tangential_stiffness_ratio", [](MaterialDef& m) { m.contact.tangential_stiffness_ratio = 0; }},
      {"material.contact.normal_damping_ratio", [](MaterialDef& m) { m.contact.normal_damping_ratio = NAN; }},
      {"material.contact.tangential_damping_ratio", [](MaterialDef& m) { m.contact.tangential_damping_ratio = 11; }},
  };
  for (const auto& [name, mutate] : cases) {
    World w = must(World::create({}));
    MaterialDef m;
    mutate(m);
    const Status s = w.add_material(m).status();
    expect_rejected(s, name);
  }
  World w = must(World::create({}));
  MaterialDef m;
  m.contact.restitution = 1.5;
  EXPECT_NE(w.add_material(m).status().message.find("(0, 1]"), std::string::npos);
}

TEST(BadInput, WallAndParticleParametersAreNamed) {
  World w = must(World::create({}));
  const MaterialId mid = must(w.add_material({}));
  expect_rejected(w.add_plane_wall({{0, 0, 0}, {0, 0, 0}, {}, mid}).status(), "plane.normal");
  expect_rejected(w.add_plane_wall({{NAN, 0, 0}, {0, 0, 1}, {}, mid}).status(), "plane.point.x");
  expect_rejected(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {0, 0, 1e9}, mid}).status(), "plane.velocity.z");
  expect_rejected(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, MaterialId{7}}).status(), "plane.material");
  expect_rejected(w.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, -1.0, 0.1, 0.0, mid}).status(), "cylinder.radius");
  expect_rejected(w.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, 0.1, 0.0, 0.0, mid}).status(), "cylinder.height");
  expect_rejected(w.add_cylinder_wall({{0, 0, 0}, {0, 0, 0}, 0.1, 0.1, 0.0, mid}).status(), "cylinder.axis");
  expect_rejected(w.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, 0.1, 0.1, NAN, mid}).status(),
                  "cylinder.angular_velocity");
  expect_rejected(w.add_disk_wall({{0, 0, 0}, {0, 0, 1}, 0.0, 0.0, {}, mid}).status(), "disk.radius");
  expect_rejected(w.add_disk_wall({{0, 0, 0}, {0, 0, 1}, 0.1, 1e9, {}, mid}).status(), "disk.angular_velocity");
  expect_rejected(w.add_sphere({{0, 0, 0}, 0.0, {}, {}, mid}).status(), "sphere.radius");
  expect_rejected(w.add_sphere({{0, 0, 2.0}, 0.001, {}, {}, mid}).status(), "sphere.position.z");
  expect_rejected(w.add_sphere({{0, 0, 0}, 0.001, {NAN, 0, 0}, {}, mid}).status(), "sphere.velocity.x");
  expect_rejected(w.add_sphere({{0, 0, 0}, 0.001, {}, {}, MaterialId{3}}).status(), "sphere.material");
  const std::vector<Vec3> pos(2);
  const std::vector<double> radii(3, 0.001);
  expect_rejected(w.add_spheres(pos, radii, mid).status(), "radii");
  expect_rejected(w.set_velocity(ParticleId{99}, {}, {}), "id");
  expect_rejected(w.advance(-1.0).status, "advance.duration");
  expect_rejected(w.set_contact_law(mid, MaterialId{5}, {}), "set_contact_law.b");
  ContactLaw bad;
  bad.k_load = 0;
  expect_rejected(w.set_contact_law(mid, mid, bad), "contact_law.k_load");
  const WallId plane = must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, mid}));
  const WallId plate = must(w.add_hatched_plate(HatchedPlateDef{}));
  expect_rejected(w.set_wall_velocity(WallId{42}, {0, 0, 1}), "wall");
  expect_rejected(w.set_wall_velocity(plane, {0, NAN, 0}), "velocity.y");
  expect_rejected(w.set_wall_velocity(plate, {0, 0, 1}), "wall");
  EXPECT_TRUE(w.set_wall_velocity(plane, {0, 0, 1e-3}).ok());
  ContactLaw hooke = liggghts_hooke_law(3e6, 0.3, 3e6, 0.3, 0.25, 1.0);
  hooke.young_modulus = 0;
  expect_rejected(w.set_contact_law(mid, mid, hooke), "contact_law.young_modulus");
  hooke = liggghts_hooke_law(3e6, 0.3, 3e6, 0.3, 0.25, 1.0);
  hooke.characteristic_velocity = -1;
  expect_rejected(w.set_contact_law(mid, mid, hooke), "contact_law.characteristic_velocity");
}

TEST(BadInput, MaterialsOfTwoContactModelsWithoutAPairLawAreRefusedNamingThePair) {
  World w = must(World::create({}));
  const MaterialId a = must(w.add_material({}));
  MaterialDef hooke;
  hooke.contact = liggghts_hooke_law(3e6, 0.3, 3e6, 0.3, 0.25, 1.0);
  const MaterialId b = must(w.add_material(hooke));
  must(w.add_sphere({{0, 0, 0}, 0.002, {}, {}, a}));
  must(w.add_sphere({{0.02, 0, 0}, 0.002, {}, {}, b}));
  const StepStatus s = w.advance_steps(1);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.status.message.find("contact_law[0,1].model: material 0 uses walton_braun and material 1 hooke"),
            std::string::npos)
      << s.status.message;
  ASSERT_TRUE(w.set_contact_law(a, b, hooke.contact).ok());
  EXPECT_TRUE(w.advance_steps(1).ok());
}

TEST(BadInput, RollingResistanceOutOfRangeIsRefusedNamingIt) {
  World w = must(World::create({}));
  const MaterialId a = must(w.add_material({}));
  ContactLaw l;
  l.rolling = RollingModel::epsd;
  l.rolling_friction = 11;
  expect_rejected(w.set_contact_law(a, a, l), "contact_law.rolling_friction");
  l.rolling_friction = 0.1;
  l.rolling_damping = -0.5;
  expect_rejected(w.set_contact_law(a, a, l), "contact_law.rolling_damping");
  l.rolling_damping = 0.3;
  l.rolling = static_cast<RollingModel>(9);
  expect_rejected(w.set_contact_law(a, a, l), "contact_law.rolling");
}

TEST(BadInput, CohesionOutOfRangeIsRefusedNamingIt) {
  World w = must(World::create({}));
  const MaterialId a = must(w.add_material({}));
  ContactLaw l;
  l.cohesion = CohesionModel::sjkr;
  l.cohesion_energy_density = -1;
  expect_rejected(w.set_contact_law(a, a, l), "contact_law.cohesion_energy_density");
  l.cohesion_energy_density = 1e4;
  l.cohesion = static_cast<CohesionModel>(7);
  expect_rejected(w.set_contact_law(a, a, l), "contact_law.cohesion");
  for (auto [field, value] :
       {std::pair{&ContactLaw::bridge_volume, 0.0}, std::pair{&ContactLaw::surface_tension, -1.0},
        std::pair{&ContactLaw::contact_angle, 2.0}, std::pair{&ContactLaw::liquid_viscosity, -1.0},
        std::pair{&ContactLaw::bridge_min_gap, 0.0}}) {
    ContactLaw bridge;
    bridge.cohesion = CohesionModel::liquid_bridge;
    bridge.*field = value;
    EXPECT_FALSE(w.set_contact_law(a, a, bridge).ok());
  }
  ContactLaw bad_angle;
  bad_angle.contact_angle = 2.0;
  expect_rejected(w.set_contact_law(a, a, bad_angle), "contact_law.contact_angle");
}

TEST(TimeStep, CoarseStepWarnsNamingBothNumbersAndVeryCoarseStepIsRefused) {
  std::vector<std::string> logged;
  WorldConfig cfg;
  cfg.time_step = 1.856e-5;  // the peer's step: 3.75 steps per unloading quarter-period at e = 0.25
  cfg.log = [&](LogLevel level, std::string_view text) {
    if (level == LogLevel::warning) logged.emplace_back(text);
  };
  World w = must(World::create(cfg));
  const MaterialId mid = must(w.add_material({}));
  must(w.add_sphere({{0, 0, 0}, kRadius, {}, {}, mid}));
  must(w.advance_steps(1).status);
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_NE(logged[0].find("3.75"), std::string::npos) << logged[0];
  EXPECT_NE(logged[0].find("1.856e-05"), std::string::npos) << logged[0];
  EXPECT_EQ(w.warnings().size(), 1u);

  cfg.time_step = 4e-5;  // 1.74 steps
  World coarse = must(World::create(cfg));
  const MaterialId m2 = must(coarse.add_material({}));
  must(coarse.add_sphere({{0, 0, 0}, kRadius, {}, {}, m2}));
  const StepStatus s = coarse.advance_steps(1);
  EXPECT_EQ(s.status.code, StatusCode::time_step_too_large);
  EXPECT_NE(s.status.message.find("allow_coarse_time_step"), std::string::npos);
  cfg.allow_coarse_time_step = true;
  World forced = must(World::create(cfg));
  const MaterialId m3 = must(forced.add_material({}));
  must(forced.add_sphere({{0, 0, 0}, kRadius, {}, {}, m3}));
  EXPECT_TRUE(forced.advance_steps(1).ok());
}

TEST(TimeStep, AutomaticStepIsTheStatedFractionOfTheStiffestQuarterPeriod) {
  WorldConfig cfg;
  cfg.steps_per_quarter_period = 12.0;
  World w = must(World::create(cfg));
  const MaterialId mid = must(w.add_material({}));
  must(w.add_sphere({{0, 0, 0}, kRadius, {}, {}, mid}));
  const double m_eff = 0.5 * pellet_mass(), k2 = kLoad / (0.25 * 0.25);
  const double quarter = 0.5 * M_PI * std::sqrt(m_eff / k2);  // the unloading branch is stiffest here
  EXPECT_NEAR(w.time_step(), quarter / 12.0, 1e-15);
  EXPECT_NEAR(w.steps_per_quarter_period(), 12.0, 1e-9);
}

}  // namespace
}  // namespace dem::test
