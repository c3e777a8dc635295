// The candidate library (issue 18, part 3): each effect's parameter lands in the law or the
// configuration it names, the kinds follow what the baseline has, and a value outside the prior
// range is refused naming the parameter and the range.
#include <gtest/gtest.h>

#include "candidates.hpp"

namespace {

spheronizer::Config ref() {
  spheronizer::Config c;
  EXPECT_TRUE(spheronizer::apply_toml(c, spheronizer::ref_toml(), "REF").ok());
  return c;
}

const diagnose::Candidate& find(const std::vector<diagnose::Candidate>& lib, const std::string& effect) {
  for (const auto& k : lib)
    if (k.effect == effect) return k;
  ADD_FAILURE() << "no candidate " << effect;
  return lib.front();
}

TEST(Candidates, EveryIssueEffectIsThereWithItsKind) {
  const spheronizer::Config c = ref();
  const auto lib = diagnose::candidate_library(c);
  const std::vector<std::pair<std::string, diagnose::EffectKind>> expected{
      {"rolling_resistance", diagnose::EffectKind::missing_physics},
      {"cohesion", diagnose::EffectKind::missing_physics},
      {"size_distribution", diagnose::EffectKind::missing_physics},
      {"wall_friction", diagnose::EffectKind::recalibration},
      {"plate_friction", diagnose::EffectKind::recalibration},
      {"particle_friction", diagnose::EffectKind::recalibration},
      {"restitution", diagnose::EffectKind::recalibration},
      {"restitution_speed_dependence", diagnose::EffectKind::missing_physics},
      {"stiffness", diagnose::EffectKind::recalibration},
      {"drag", diagnose::EffectKind::missing_physics}};
  ASSERT_EQ(lib.size(), expected.size());
  for (const auto& [effect, kind] : expected) {
    const auto& k = find(lib, effect);
    EXPECT_EQ(k.kind, kind) << effect;
    EXPECT_LE(k.low, k.baseline) << effect;  // the baseline lies in the prior range (the fit can stay put)
    EXPECT_GE(k.high, k.baseline) << effect;
  }
  EXPECT_DOUBLE_EQ(find(lib, "wall_friction").baseline, 1.0);  // REF's CoF
  EXPECT_DOUBLE_EQ(find(lib, "stiffness").baseline, 0.8);      // REF's ST [N/mm]
  // a baseline that already rolls: rolling resistance is a recalibration of its mu_r
  spheronizer::Config rolling = c;
  ASSERT_TRUE(spheronizer::apply_set(rolling, "material.rolling=cdt").ok());
  ASSERT_TRUE(spheronizer::apply_set(rolling, "material.rolling_friction=0.05").ok());
  const auto lib2 = diagnose::candidate_library(rolling);
  EXPECT_EQ(find(lib2, "rolling_resistance").kind, diagnose::EffectKind::recalibration);
  EXPECT_DOUBLE_EQ(find(lib2, "rolling_resistance").baseline, 0.05);
}

TEST(Candidates, ParametersLandInTheLawsTheyName) {
  const spheronizer::Config c = ref();
  const auto lib = diagnose::candidate_library(c);
  using P = spheronizer::Pair;
  auto law = [](const spheronizer::Config& x, P p) { return spheronizer::resolved_law(x, p); };
  {
    auto m = diagnose::with_candidate(c, find(lib, "wall_friction"), 0.3);
    ASSERT_TRUE(m.ok()) << m.status().message;
    EXPECT_DOUBLE_EQ(law(*m, P::particle_wall).friction, 0.3);
    EXPECT_DOUBLE_EQ(law(*m, P::particle_plate).friction, 1.0);  // the others stay
    EXPECT_DOUBLE_EQ(law(*m, P::particle_particle).friction, 1.0);
  }
  {
    auto m = diagnose::with_candidate(c, find(lib, "plate_friction"), 0.4);
    ASSERT_TRUE(m.ok());
    EXPECT_DOUBLE_EQ(law(*m, P::particle_plate).friction, 0.4);
    EXPECT_DOUBLE_EQ(law(*m, P::particle_wall).friction, 1.0);
  }
  {
    auto m = diagnose::with_candidate(c, find(lib, "rolling_resistance"), 0.05);
    ASSERT_TRUE(m.ok()) << m.status().message;
    EXPECT_EQ(law(*m, P::particle_particle).rolling, dem::RollingModel::cdt);
    EXPECT_DOUBLE_EQ(law(*m, P::particle_particle).rolling_friction, 0.05);
    EXPECT_DOUBLE_EQ(law(*m, P::particle_wall).rolling_friction, 0.05);
  }
  {
    auto m = diagnose::with_candidate(c, find(lib, "cohesion"), 5000);
    ASSERT_TRUE(m.ok()) << m.status().message;
    EXPECT_EQ(law(*m, P::particle_particle).cohesion, dem::CohesionModel::sjkr);
    EXPECT_DOUBLE_EQ(law(*m, P::particle_plate).cohesion_energy_density, 5000);
  }
  {
    auto m = diagnose::with_candidate(c, find(lib, "stiffness"), 1.6);
    ASSERT_TRUE(m.ok());
    EXPECT_DOUBLE_EQ(law(*m, P::particle_particle).k_load, 1600.0);  // N/mm in the file, N/m inside
  }
  {
    auto m = diagnose::with_candidate(c, find(lib, "size_distribution"), 0.3);
    ASSERT_TRUE(m.ok()) << m.status().message;
    EXPECT_EQ(m->size_distribution, "normal");
    EXPECT_DOUBLE_EQ(m->size_sd, 0.0003);
    EXPECT_TRUE(find(lib, "size_distribution").needs_refill);
    EXPECT_TRUE(find(lib, "cohesion").needs_refill);  // shapes the bed as it forms
    EXPECT_FALSE(find(lib, "plate_friction").needs_refill);
  }
  {
    auto m = diagnose::with_candidate(c, find(lib, "drag"), 1.204);
    ASSERT_TRUE(m.ok());
    EXPECT_TRUE(m->air_drag);
    EXPECT_DOUBLE_EQ(m->air_density, 1.204);
  }
  const auto bad = diagnose::with_candidate(c, find(lib, "restitution"), 1.5);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message.find("process.CoR = 1.5 outside its prior range [0.05, 0.95]"), std::string::npos)
      << bad.status().message;
}

TEST(Candidates, EveryPriorRangeEndMakesAValidModel) {
  for (const char* model : {"walton_braun", "hooke"}) {
    spheronizer::Config c = ref();
    ASSERT_TRUE(spheronizer::apply_set(c, std::string("material.model=") + model).ok());
    for (const auto& k : diagnose::candidate_library(c))
      for (double v : {k.low, k.baseline, k.high}) {
        auto m = diagnose::with_candidate(c, k, v);
        EXPECT_TRUE(m.ok()) << model << " " << k.effect << " at " << v << ": " << m.status().message;
      }
  }
}

TEST(Candidates, HookeBaselineFitsTheYoungsModuliTogether) {
  spheronizer::Config c = ref();
  ASSERT_TRUE(spheronizer::apply_set(c, "material.model=hooke").ok());
  const auto lib = diagnose::candidate_library(c);
  const auto& k = find(lib, "stiffness");
  EXPECT_EQ(k.parameter, "material.young_particle");
  auto m = diagnose::with_candidate(c, k, 2.0 * c.young_particle);
  ASSERT_TRUE(m.ok()) << m.status().message;
  EXPECT_NEAR(m->young_wall, 2.0 * c.young_wall, 1e-9 * c.young_wall);
  for (const auto& x : lib)
    EXPECT_NE(x.effect, "restitution_speed_dependence");  // hooke's e does not move with speed here
}

}  // namespace
