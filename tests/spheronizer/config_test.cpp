// The spheronizer configuration: REF round-trips, partial files override only their keys, every
// key is validated by name and range, --set short names.
#include <gtest/gtest.h>

#include "config.hpp"
#include "ref_config.hpp"

namespace spheronizer {
namespace {

using test::ref;

TEST(SpheronizerConfig, RefIsTheSeedsTable2ReferenceInSi) {
  const Config c = ref();
  EXPECT_DOUBLE_EQ(c.plate_rpm, 1000.0);
  EXPECT_DOUBLE_EQ(c.load_kg, 0.6);
  EXPECT_DOUBLE_EQ(c.pellet_radius, 0.002);
  EXPECT_DOUBLE_EQ(c.restitution, 0.25);
  EXPECT_DOUBLE_EQ(c.stiffness, 800.0);
  EXPECT_DOUBLE_EQ(c.stiffness_wall, 800.0);
  EXPECT_DOUBLE_EQ(c.friction, 1.0);
  EXPECT_DOUBLE_EQ(c.vessel_radius, 0.15);
  EXPECT_DOUBLE_EQ(c.lid_height, 0.24);
}

TEST(SpheronizerConfig, ResolvedConfigurationRoundTrips) {
  Config a = ref();
  ASSERT_TRUE(apply_set(a, "ROT=1500").ok());
  const std::string text = to_toml(a);
  Config b;
  ASSERT_TRUE(apply_toml(b, text, "round-trip").ok());
  EXPECT_EQ(to_toml(b), text);
  EXPECT_DOUBLE_EQ(b.plate_rpm, 1500.0);
}

TEST(SpheronizerConfig, PartialFileOverridesOnlyItsKeys) {
  Config c = ref();
  ASSERT_TRUE(apply_toml(c, "[process]\nLOAD = 900.0\nST = 1.6\n", "partial.toml").ok());
  EXPECT_DOUBLE_EQ(c.load_kg, 0.9);
  EXPECT_DOUBLE_EQ(c.stiffness, 1600.0);
  EXPECT_DOUBLE_EQ(c.stiffness_wall, 1600.0);  // follows ST unless given (the seed: both = ST)
  EXPECT_DOUBLE_EQ(c.plate_rpm, 1000.0);
  EXPECT_DOUBLE_EQ(c.pellet_radius, 0.002);
}

TEST(SpheronizerConfig, UnknownKeysAndBadValuesAreNamed) {
  auto error = [](const std::string& text) {
    Config c = ref();
    const dem::Status s = apply_toml(c, text, "bad.toml");
    return s.ok() ? check_config(c).message : s.message;  // keys alone, then the whole configuration
  };
  EXPECT_NE(error("[process]\nROTT = 5\n").find("process.ROTT"), std::string::npos);
  EXPECT_NE(error("[proces]\nROT = 5\n").find("proces.ROT"), std::string::npos);
  EXPECT_NE(error("[process]\nCoR = 1.5\n").find("process.CoR"), std::string::npos);
  EXPECT_NE(error("[process]\nCoR = 1.5\n").find("[0.001, 1]"), std::string::npos);
  EXPECT_NE(error("[process]\nLOAD = \"heavy\"\n").find("must be a number"), std::string::npos);
  EXPECT_NE(error("[geometry]\nplate = \"round\"\n").find("geometry.plate"), std::string::npos);
  EXPECT_NE(error("[geometry]\nplate = \"stl\"\n").find("geometry.plate_stl"), std::string::npos);
  EXPECT_NE(error("[time]\nspinup_max_s = 0.1\n").find("time.spinup_max_s"), std::string::npos);
  EXPECT_NE(error("[run]\nthreads = 1.5\n").find("run.threads"), std::string::npos);
  EXPECT_NE(error("[process\nROT = 1\n").find("bad.toml:1"), std::string::npos);  // TOML syntax, with line
  EXPECT_NE(error("[piv]\ndelta_r = 4.0\n").find("list of numbers"), std::string::npos);
  EXPECT_NE(error("[piv]\ndelta_r = [4.0, 2.0]\n").find("must be increasing"), std::string::npos);
  EXPECT_NE(error("[piv]\ndelta_r = [0.0]\n").find("piv.delta_r"), std::string::npos);
  EXPECT_NE(error("[piv]\nmode = \"ptv\"\n").find("particles, piv"), std::string::npos);
  EXPECT_NE(error("[piv]\nsector_centre_deg = 170.0\n").find("piv.sector_width_deg"), std::string::npos);
  EXPECT_NE(
      error("[geometry]\nquarter_wedge = 1\nplate = \"stl\"\nplate_stl = \"p.stl\"\n").find("geometry.quarter_wedge"),
      std::string::npos);
  EXPECT_NE(error("[geometry]\nquarter_wedge = 1\n[piv]\nsector_width_deg = 90.0\n").find("piv.sector_width_deg"),
            std::string::npos);
  EXPECT_NE(error("[geometry]\nquarter_wedge = 2\n").find("geometry.quarter_wedge"), std::string::npos);
  EXPECT_NE(error("[material]\nrolling = \"spin\"\n").find("none, cdt, epsd, epsd2"), std::string::npos);
  EXPECT_NE(error("[material]\nrolling_friction = 11\n").find("material.rolling_friction"), std::string::npos);
  EXPECT_NE(error("[material]\nrolling_damping = -1\n").find("[0, 10]"), std::string::npos);
  EXPECT_NE(error("[material]\ncohesion = \"glue\"\n").find("none, sjkr, sjkr2, liquid_bridge"), std::string::npos);
  EXPECT_NE(error("[material]\ncontact_angle = 120\n").find("material.contact_angle"), std::string::npos);
  EXPECT_NE(error("[material]\nbridge_volume = 0\n").find("material.bridge_volume"), std::string::npos);
  EXPECT_NE(error("[material]\ncohesion_energy_density = -5\n").find("material.cohesion_energy_density"),
            std::string::npos);
}

TEST(SpheronizerConfig, CameraListsRoundTripInMillimetres) {
  Config c = ref();
  ASSERT_TRUE(apply_set(c, "piv.delta_r=1,3,6,12").ok());
  ASSERT_EQ(c.piv_delta_r.size(), 4u);
  EXPECT_DOUBLE_EQ(c.piv_delta_r[3], 0.012);
  Config b;
  ASSERT_TRUE(apply_toml(b, to_toml(c), "round-trip").ok());
  EXPECT_EQ(b.piv_delta_r, c.piv_delta_r);
  EXPECT_NE(to_toml(c).find("delta_r = [1, 3, 6, 12]"), std::string::npos) << to_toml(c);
}

TEST(SpheronizerConfig, SetTakesTheSeedsShortNames) {
  Config c = ref();
  for (const char* kv :
       {"ROT=500", "LOAD=300", "PS=0.8", "CoR=0.1", "ST=0.4", "CoF=0.5", "average_s=0.25", "threads=1"})
    ASSERT_TRUE(apply_set(c, kv).ok()) << kv;
  EXPECT_DOUBLE_EQ(c.plate_rpm, 500.0);
  EXPECT_DOUBLE_EQ(c.load_kg, 0.3);
  EXPECT_DOUBLE_EQ(c.pellet_radius, 0.0008);
  EXPECT_DOUBLE_EQ(c.restitution, 0.1);
  EXPECT_DOUBLE_EQ(c.stiffness, 400.0);
  EXPECT_DOUBLE_EQ(c.stiffness_wall, 400.0);
  EXPECT_DOUBLE_EQ(c.friction, 0.5);
  EXPECT_DOUBLE_EQ(c.average_s, 0.25);
  EXPECT_EQ(c.threads, 1);
  EXPECT_NE(apply_set(c, "ROT").message.find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(apply_set(c, "FOO=1").message.find("FOO"), std::string::npos);
  EXPECT_NE(apply_set(c, "ROT=fast").message.find("not a number"), std::string::npos);
}

}  // namespace
}  // namespace spheronizer
