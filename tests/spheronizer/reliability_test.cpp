// Issue 13's tool-level defects, each with the check that failed before its fix: ST and ST_wall
// the same whichever way ST is named, --set order free, a folder as --config refused, paths in a
// file relative to the file, the shortest round-trip decimal, restart files that refuse damage and
// another configuration naming the keys, and loaded states checked before the first step.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "atomic_file.hpp"
#include "config.hpp"
#include "ref_config.hpp"
#include "restart_file.hpp"
#include "run.hpp"

namespace spheronizer {
namespace {

using test::ref;

std::string temp_dir(const std::string& name) {
  const std::string d = testing::TempDir() + "/reliability_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(SpheronizerReliability, StSetsStWallHoweverItIsNamedUnlessStWallIsGiven) {
  for (const char* kv : {"ST=1.6", "process.ST=1.6"}) {
    Config c = ref();
    ASSERT_TRUE(apply_set(c, kv).ok());
    EXPECT_DOUBLE_EQ(c.stiffness, 1600.0) << kv;
    EXPECT_DOUBLE_EQ(c.stiffness_wall, 1600.0) << kv;  // the seed: particle-wall = particle-particle
  }
  Config f = ref();
  ASSERT_TRUE(apply_toml(f, "[process]\nST = 1.6\n", "a.toml").ok());
  EXPECT_DOUBLE_EQ(f.stiffness_wall, 1600.0);
  Config g = ref();  // given explicitly, in either order: ST_wall stays
  ASSERT_TRUE(apply_set(g, "process.ST_wall=3").ok());
  ASSERT_TRUE(apply_set(g, "process.ST=1.6").ok());
  EXPECT_DOUBLE_EQ(g.stiffness_wall, 3000.0);
  Config h = ref();
  ASSERT_TRUE(apply_toml(h, "[process]\nST = 1.6\nST_wall = 0.4\n", "b.toml").ok());
  EXPECT_DOUBLE_EQ(h.stiffness, 1600.0);
  EXPECT_DOUBLE_EQ(h.stiffness_wall, 400.0);
}

TEST(SpheronizerReliability, SetOrderDoesNotMatterTheWholeConfigIsCheckedOnce) {
  Config a = ref(), b = ref();
  ASSERT_TRUE(apply_set(a, "geometry.plate=stl").ok());
  ASSERT_TRUE(apply_set(a, "geometry.plate_stl=F.stl").ok());
  ASSERT_TRUE(apply_set(b, "geometry.plate_stl=F.stl").ok());
  ASSERT_TRUE(apply_set(b, "geometry.plate=stl").ok());
  EXPECT_TRUE(check_config(a).ok()) << check_config(a).message;
  EXPECT_EQ(to_toml(a), to_toml(b));
  Config c = ref();
  ASSERT_TRUE(apply_set(c, "geometry.plate=stl").ok());
  EXPECT_NE(check_config(c).message.find("geometry.plate_stl"), std::string::npos);
}

TEST(SpheronizerReliability, AFolderAsConfigIsRefusedAndAMissingFileNamed) {
  const std::string d = temp_dir("config_dir");
  Config c = ref();
  const dem::Status s = apply_toml_file(c, d);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("is a folder"), std::string::npos) << s.message;
  const dem::Status m = apply_toml_file(c, d + "/none.toml");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.message.find("No such file"), std::string::npos) << m.message;
}

TEST(SpheronizerReliability, PathsInAFileAreRelativeToThatFile) {
  const std::string d = temp_dir("paths");
  std::filesystem::create_directories(d + "/case");
  std::ofstream(d + "/case/case.toml") << "[geometry]\nplate_stl = \"plates/p.stl\"\n[run]\n"
                                          "initial_state = \"/abs/state.dump\"\n";
  Config c = ref();
  ASSERT_TRUE(apply_toml_file(c, d + "/case/case.toml").ok());
  EXPECT_EQ(c.plate_stl, std::filesystem::path(d + "/case/plates/p.stl").lexically_normal().string());
  EXPECT_EQ(c.initial_state, "/abs/state.dump");  // absolute paths stay
  ASSERT_TRUE(apply_set(c, "geometry.plate_stl=here.stl").ok());
  EXPECT_EQ(c.plate_stl, "here.stl");  // --set: relative to the working directory, as typed
}

TEST(SpheronizerReliability, TheConfigIsPrintedWithTheShortestRoundTripDecimal) {
  const std::string t = to_toml(ref());
  EXPECT_NE(t.find("young_particle = 3242240.2\n"), std::string::npos) << t;
  EXPECT_NE(t.find("breakage_force = 0.28\n"), std::string::npos) << t;
  EXPECT_EQ(t.find("0000000"), std::string::npos) << t;
  Config b;
  ASSERT_TRUE(apply_toml(b, t, "printed").ok());
  EXPECT_EQ(b.young_particle, 3242240.2);  // bit for bit
  EXPECT_EQ(b.breakage_force, 0.28);
  EXPECT_EQ(dem_tools::shortest_decimal(0.1 + 0.2), "0.30000000000000004");  // not rounded away
}

TEST(SpheronizerReliability, TextValuesAreEscapedSoThePrintedConfigReadsBack) {
  Config c = ref();
  ASSERT_TRUE(apply_set(c, "run.out_dir=out \"a\"\\b\tc").ok());
  Config b;
  const dem::Status s = apply_toml(b, to_toml(c), "printed");
  ASSERT_TRUE(s.ok()) << s.message << "\n" << to_toml(c);
  EXPECT_EQ(b.out_dir, "out \"a\"\\b\tc");
  EXPECT_NE(apply_set(c, "run.out_dir=\xff\xfe").message.find("not valid UTF-8"), std::string::npos);
  EXPECT_TRUE(apply_set(c,
                        "run.out_dir=Pr\xc3\xbc"
                        "fung")
                  .ok());  // UTF-8 is fine
}

TEST(SpheronizerReliability, RestartFilesRefuseDamageTruncationAndOtherLayouts) {
  const std::string d = temp_dir("restart");
  const Config c = ref();
  std::string payload(100000, '\0');
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<char>(i * 7919 % 251);
  ASSERT_TRUE(write_restart_file(d + "/r.bin", c, "layout A", payload).ok());
  std::ifstream in(d + "/r.bin", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  auto good = parse_restart_file(bytes, "r.bin", "layout A");
  ASSERT_TRUE(good.ok()) << good.status().message;
  EXPECT_EQ(good->payload, payload);
  EXPECT_EQ(good->config_toml, to_toml(c, false));
  EXPECT_EQ(good->dynamics_digest, dynamics_digest(c));
  EXPECT_TRUE(check_continuation(*good, c, "r.bin").ok());
  RestartContents other_digest = *good;  // the same keys, another digest: refused
  other_digest.dynamics_digest ^= 1;
  EXPECT_NE(check_continuation(other_digest, c, "r.bin").message.find("digest"), std::string::npos);
  std::string flipped = bytes;  // 64 flipped bytes in the middle, as the user did
  for (std::size_t i = 0; i < 64; ++i)
    flipped[bytes.size() / 2 + i] = static_cast<char>(~flipped[bytes.size() / 2 + i]);
  auto damaged = parse_restart_file(flipped, "r.bin", "layout A");
  ASSERT_FALSE(damaged.ok());
  EXPECT_NE(damaged.status().message.find("damaged"), std::string::npos) << damaged.status().message;
  auto cut = parse_restart_file(bytes.substr(0, bytes.size() - 1), "r.bin", "layout A");
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.status().message.find("truncated"), std::string::npos);
  EXPECT_NE(parse_restart_file(bytes, "r.bin", "layout B").status().message.find("layout"), std::string::npos);
  EXPECT_NE(parse_restart_file("SPHRST01....", "old.bin", "layout A").status().message.find("format 1"),
            std::string::npos);
  EXPECT_NE(parse_restart_file("hello", "x", "layout A").status().message.find("not a spheronizer restart"),
            std::string::npos);
  auto missing = read_restart_file(d + "/none.bin", "layout A");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message.find("No such file"), std::string::npos) << missing.status().message;
}

TEST(SpheronizerReliability, AContinuationWithAnotherConfigurationNamesTheKeys) {
  const Config then = ref();
  const std::string written = to_toml(then, false);
  Config now = then;
  EXPECT_TRUE(check_continuation(written, now, "r.bin").ok());
  ASSERT_TRUE(apply_set(now, "average_s=2").ok());  // free: the averaging length
  ASSERT_TRUE(apply_set(now, "threads=1").ok());
  EXPECT_TRUE(check_continuation(written, now, "r.bin").ok());
  EXPECT_EQ(dynamics_digest(then), dynamics_digest(now));
  ASSERT_TRUE(apply_set(now, "LOAD=300").ok());
  ASSERT_TRUE(apply_set(now, "CoR=0.5").ok());
  ASSERT_TRUE(apply_set(now, "geometry.vessel_diameter=250").ok());
  EXPECT_NE(dynamics_digest(then), dynamics_digest(now));
  const dem::Status s = check_continuation(written, now, "r.bin");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("process.LOAD: 600 (restart) vs 300 (now)"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("process.CoR: 0.25 (restart) vs 0.5 (now)"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("geometry.vessel_diameter: 300 (restart) vs 250 (now)"), std::string::npos) << s.message;
  EXPECT_EQ(s.message.find("time.average_s:"), std::string::npos) << s.message;
}

DumpFrame frame_of(std::initializer_list<DumpAtom> atoms) {
  DumpFrame f;
  f.atoms = atoms;
  return f;
}

std::string check_message(const DumpFrame& f, Config c = ref()) {
  return check_initial_state(f, c, [](const std::string&) {}).message;
}

TEST(SpheronizerReliability, LoadedStatesAreCheckedNamingTheAtoms) {
  const double r = 0.002;
  auto at = [&](std::uint64_t id, double x, double y, double z, double radius = 0.002) {
    DumpAtom a;
    a.id = id;
    a.position = {x, y, z};
    a.radius = radius;
    return a;
  };
  EXPECT_EQ(check_message(frame_of({at(1, 0.0, 0.0, 0.01), at(2, 0.01, 0.0, 0.01)})), "");  // a valid start
  EXPECT_NE(check_message(frame_of({at(1, 0, 0, 0.01), at(2, 0, 0, 0.01)})).find("atoms 1 and 2 overlap by 200 %"),
            std::string::npos);
  // 87 % of the radius
  EXPECT_NE(check_message(frame_of({at(1, 0, 0, 0.01), at(2, 2 * r - 0.87 * r, 0, 0.01)})).find("overlap by 87 %"),
            std::string::npos);
  EXPECT_NE(check_message(frame_of({at(3, 0.16, 0, 0.01)})).find("atom 3: centre outside the vessel"),
            std::string::npos);
  EXPECT_NE(check_message(frame_of({at(4, 0, 0, -0.003)})).find("atom 4: centre below the plate"), std::string::npos);
  EXPECT_NE(check_message(frame_of({at(5, 0, 0, 0.01), at(5, 0.05, 0, 0.01)})).find("atom 5: the id appears twice"),
            std::string::npos);
  const std::string big = check_message(frame_of({at(6, 0, 0, 0.6, 0.5)}));
  EXPECT_NE(big.find("atom 6: radius 500 mm is outside PS +- 25 %"), std::string::npos) << big;
  Config warn = ref();
  ASSERT_TRUE(apply_set(warn, "run.initial_state_check=warn").ok());
  std::string warned;
  EXPECT_TRUE(check_initial_state(frame_of({at(1, 0, 0, 0.01), at(2, 0, 0, 0.01)}), warn, [&](const std::string& m) {
                warned = m;
              }).ok());
  EXPECT_NE(warned.find("overlap by 200 %"), std::string::npos);  // coincident: 2r deep
}

}  // namespace
}  // namespace spheronizer
