// The spheronizer's contact law per pair ([pair.particle_particle], [pair.particle_wall],
// [pair.particle_plate]) and the mapping of today's [process] / [material] keys onto them:
// - every case file of examples/spheronizer/cases/ resolves to the laws its keys mean, as read
//   here from the file itself with the seed's REF values for the keys it does not give (Table 2:
//   CoR 0.25, ST 0.8 N/mm, CoF 1), and a file that states the same laws in [pair.*] sections
//   resolves to the same laws, field by field;
// - a hooke-law file with young_particle / young_wall gets LIGGGHTS' Y_eff per pair, and the same
//   file written per pair gets the same laws;
// - a pair key changes its pair alone; the wall-only keys reach the wall and the plate;
// - the resolved TOML round-trips with pair keys given and not given.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "config.hpp"
#include "ref_config.hpp"

namespace spheronizer {
namespace {

using test::ref;

/// Every field of two laws, exactly.
void expect_same_law(const dem::ContactLaw& a, const dem::ContactLaw& b, const std::string& what) {
  EXPECT_EQ(a.model, b.model) << what;
  EXPECT_EQ(a.k_load, b.k_load) << what;
  EXPECT_EQ(a.restitution, b.restitution) << what;
  EXPECT_EQ(a.friction, b.friction) << what;
  EXPECT_EQ(a.tangential_stiffness_ratio, b.tangential_stiffness_ratio) << what;
  EXPECT_EQ(a.normal_damping_ratio, b.normal_damping_ratio) << what;
  EXPECT_EQ(a.tangential_damping_ratio, b.tangential_damping_ratio) << what;
  EXPECT_EQ(a.young_modulus, b.young_modulus) << what;
  EXPECT_EQ(a.characteristic_velocity, b.characteristic_velocity) << what;
  EXPECT_EQ(a.rolling, b.rolling) << what;
  EXPECT_EQ(a.rolling_friction, b.rolling_friction) << what;
  EXPECT_EQ(a.rolling_damping, b.rolling_damping) << what;
  EXPECT_EQ(a.cohesion, b.cohesion) << what;
  EXPECT_EQ(a.cohesion_energy_density, b.cohesion_energy_density) << what;
  EXPECT_EQ(a.bridge_volume, b.bridge_volume) << what;
  EXPECT_EQ(a.surface_tension, b.surface_tension) << what;
  EXPECT_EQ(a.contact_angle, b.contact_angle) << what;
  EXPECT_EQ(a.liquid_viscosity, b.liquid_viscosity) << what;
  EXPECT_EQ(a.bridge_min_gap, b.bridge_min_gap) << what;
  EXPECT_EQ(a.cohesion_tangential_reduce, b.cohesion_tangential_reduce) << what;
}

constexpr Pair kPairs[3] = {Pair::particle_particle, Pair::particle_wall, Pair::particle_plate};

TEST(SpheronizerPairLaws, EveryCaseFileResolvesToTheLawsItsKeysMeanAndItsPerPairFormToTheSame) {
  const std::filesystem::path dir = std::filesystem::path(DEM_SOURCE_DIR) / "examples/spheronizer/cases";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    Config c = ref();
    ASSERT_TRUE(apply_toml_file(c, entry.path().string()).ok()) << name;
    // what the file says, read here: its [process] keys over the seed's REF (Table 2)
    const toml::table t = toml::parse_file(entry.path().string());
    const double cor = t["process"]["CoR"].value_or(0.25), st = t["process"]["ST"].value_or(0.8),
                 cof = t["process"]["CoF"].value_or(1.0);
    for (const Pair p : kPairs) {
      const dem::ContactLaw l = resolved_law(c, p);
      const std::string what = name + " " + kPairNames[static_cast<int>(p)];
      EXPECT_EQ(l.model, dem::ContactModel::walton_braun) << what;
      EXPECT_DOUBLE_EQ(l.k_load, st * 1e3) << what;  // N/mm -> N/m; ST_wall follows ST
      EXPECT_DOUBLE_EQ(l.restitution, cor) << what;
      EXPECT_DOUBLE_EQ(l.friction, cof) << what;
      EXPECT_DOUBLE_EQ(l.tangential_stiffness_ratio, 2.0 / 7.0) << what;
      EXPECT_EQ(l.rolling, dem::RollingModel::none) << what;
      EXPECT_EQ(l.cohesion, dem::CohesionModel::none) << what;
    }
    // the same laws per pair: REF's [process] keys untouched, each pair section stating them
    std::string per_pair;
    for (const Pair p : kPairs)
      per_pair += std::string("[pair.") + kPairNames[static_cast<int>(p)] +
                  "]\nmodel = \"walton_braun\"\nST = " + std::to_string(st) + "\nCoR = " + std::to_string(cor) +
                  "\nCoF = " + std::to_string(cof) + "\n";
    Config q = ref();
    ASSERT_TRUE(apply_toml(q, per_pair, name + " per pair").ok()) << per_pair;
    for (const Pair p : kPairs)
      expect_same_law(resolved_law(q, p), resolved_law(c, p), name + " per pair, " + kPairNames[static_cast<int>(p)]);
  }
  EXPECT_GE(files, 14) << "REF, the twelve Table 2 cases and PIV";
}

TEST(SpheronizerPairLaws, AHookeFileWithYoungParticleAndWallGetsLiggghtsYeffPerPairAndItsPerPairFormTheSame) {
  const double yp = 5e6, yw = 2e6, nu = 0.25;
  Config c = ref();
  ASSERT_TRUE(apply_toml(c,
                         "[material]\nmodel = \"hooke\"\nyoung_particle = 5e6\nyoung_wall = 2e6\npoisson = 0.25\n"
                         "characteristic_velocity = 0.5\n[process]\nCoR = 0.4\nCoF = 0.6\n",
                         "hooke.toml")
                  .ok());
  // LIGGGHTS: 1 / Y_eff = (1 - nu_i^2) / Y_i + (1 - nu_j^2) / Y_j
  const double y_pp = 1.0 / (2.0 * (1.0 - nu * nu) / yp), y_pw = 1.0 / ((1.0 - nu * nu) / yp + (1.0 - nu * nu) / yw);
  for (const Pair p : kPairs) {
    const dem::ContactLaw l = resolved_law(c, p);
    EXPECT_EQ(l.model, dem::ContactModel::hooke);
    EXPECT_DOUBLE_EQ(l.young_modulus, p == Pair::particle_particle ? y_pp : y_pw);
    EXPECT_DOUBLE_EQ(l.restitution, 0.4);
    EXPECT_DOUBLE_EQ(l.friction, 0.6);
    EXPECT_DOUBLE_EQ(l.characteristic_velocity, 0.5);
  }
  // the per-pair form: each pair's model and Y_eff stated (as the resolved TOML prints them)
  Config q = ref();
  std::string text = "[material]\ncharacteristic_velocity = 0.5\n[process]\nCoR = 0.4\nCoF = 0.6\n";
  for (const Pair p : kPairs) {
    char y[64];
    std::snprintf(y, sizeof y, "%.17g", p == Pair::particle_particle ? y_pp : y_pw);
    text +=
        std::string("[pair.") + kPairNames[static_cast<int>(p)] + "]\nmodel = \"hooke\"\nyoung_modulus = " + y + "\n";
  }
  ASSERT_TRUE(apply_toml(q, text, "hooke per pair").ok()) << text;
  for (const Pair p : kPairs)
    expect_same_law(resolved_law(q, p), resolved_law(c, p), std::string("hooke ") + kPairNames[static_cast<int>(p)]);
}

TEST(SpheronizerPairLaws, APairKeyChangesItsPairAloneAndTheWallKeysReachWallAndPlate) {
  Config c = ref();
  ASSERT_TRUE(apply_toml(c,
                         "[material]\nrolling = \"epsd\"\nrolling_friction = 0.1\nrolling_friction_wall = 0.3\n"
                         "cohesion = \"sjkr\"\ncohesion_energy_density = 1e4\ncohesion_energy_density_wall = 2e4\n"
                         "[process]\nST_wall = 1.2\n[pair.particle_plate]\nCoF = 0.4\nrolling = \"cdt\"\n",
                         "mixed.toml")
                  .ok());
  ASSERT_TRUE(apply_set(c, "pair.particle_wall.CoR=0.5").ok());
  const dem::ContactLaw pp = resolved_law(c, Pair::particle_particle), pw = resolved_law(c, Pair::particle_wall),
                        plate = resolved_law(c, Pair::particle_plate);
  EXPECT_DOUBLE_EQ(pp.k_load, 800.0);
  EXPECT_DOUBLE_EQ(pw.k_load, 1200.0);
  EXPECT_DOUBLE_EQ(plate.k_load, 1200.0);
  EXPECT_DOUBLE_EQ(pp.friction, 1.0);
  EXPECT_DOUBLE_EQ(pw.friction, 1.0);
  EXPECT_DOUBLE_EQ(plate.friction, 0.4);
  EXPECT_DOUBLE_EQ(pp.restitution, 0.25);
  EXPECT_DOUBLE_EQ(pw.restitution, 0.5);
  EXPECT_DOUBLE_EQ(plate.restitution, 0.25);
  EXPECT_EQ(pp.rolling, dem::RollingModel::epsd);
  EXPECT_EQ(pw.rolling, dem::RollingModel::epsd);
  EXPECT_EQ(plate.rolling, dem::RollingModel::cdt);
  EXPECT_DOUBLE_EQ(pp.rolling_friction, 0.1);
  EXPECT_DOUBLE_EQ(pw.rolling_friction, 0.3);
  EXPECT_DOUBLE_EQ(plate.rolling_friction, 0.3);
  EXPECT_DOUBLE_EQ(pp.cohesion_energy_density, 1e4);
  EXPECT_DOUBLE_EQ(pw.cohesion_energy_density, 2e4);
  EXPECT_DOUBLE_EQ(plate.cohesion_energy_density, 2e4);
  // the resolved TOML round-trips: given pair keys as keys, the others as comments that follow
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("[pair.particle_plate]\nCoF = 0.4\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# CoF = 1  (follows"), std::string::npos) << text;
  Config back;
  ASSERT_TRUE(apply_toml(back, text, "round-trip").ok());
  EXPECT_EQ(to_toml(back), text);
  for (const Pair p : kPairs)
    expect_same_law(resolved_law(back, p), resolved_law(c, p),
                    std::string("round-trip ") + kPairNames[static_cast<int>(p)]);
}

TEST(SpheronizerPairLaws, BadPairKeysAreNamedWithTheirRange) {
  Config c = ref();
  dem::Status s = apply_set(c, "pair.particle_wall.CoF=300");
  EXPECT_NE(s.message.find("'pair.particle_wall.CoF': value 300 is outside the allowed range [0, 100]"),
            std::string::npos)
      << s.message;
  s = apply_toml(c, "[pair.particle_plate]\nrolling = \"spin\"\n", "bad.toml");
  EXPECT_NE(s.message.find("'pair.particle_plate.rolling': 'spin' is not one of none, cdt, epsd, epsd2"),
            std::string::npos)
      << s.message;
  s = apply_toml(c, "[pair.particle_lid]\nCoF = 0.3\n", "bad.toml");
  EXPECT_NE(s.message.find("'pair.particle_lid.CoF': unknown key"), std::string::npos) << s.message;
  s = apply_set(c, "pair.particle_particle.ST=0");
  EXPECT_NE(s.message.find("'pair.particle_particle.ST'"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace spheronizer
