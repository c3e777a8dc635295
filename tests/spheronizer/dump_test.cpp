// LIGGGHTS dumps: our writer and reader round-trip a state exactly (%.17g), the reader finds
// columns by name, and bad files are refused naming the line.
#include <fstream>

#include <gtest/gtest.h>

#include "liggghts_dump.hpp"

namespace spheronizer {
namespace {

TEST(LiggghtsDump, RoundTripsAStateAndNamesBadLines) {
  auto w = dem::World::create({});
  ASSERT_TRUE(w.ok());
  const dem::MaterialId m = *w->add_material({});
  ASSERT_TRUE(w->add_sphere({{0.01, 0.02, 0.03}, 0.002, {1.5, -2.25, 0.125}, {10, 20, 30}, m}).ok());
  ASSERT_TRUE(w->add_sphere({{-0.01, 0.1 / 3, 0.0}, 0.0021, {}, {}, m}).ok());
  const std::string path = testing::TempDir() + "/state.dump";
  ASSERT_TRUE(write_liggghts_dump(path, w->particles(), 42, 0.0015).ok());
  auto frames = read_liggghts_dump(path);
  ASSERT_TRUE(frames.ok()) << frames.status().message;
  ASSERT_EQ(frames->size(), 1u);
  const DumpFrame& f = frames->front();
  EXPECT_EQ(f.timestep, 42u);
  ASSERT_EQ(f.atoms.size(), 2u);
  EXPECT_EQ(f.atoms[0].id, 1u);  // LIGGGHTS ids start at 1
  EXPECT_EQ(f.atoms[0].position.z, 0.03 + 0.0015);
  EXPECT_EQ(f.atoms[1].position.y, 0.1 / 3);
  EXPECT_EQ(f.atoms[0].velocity.y, -2.25);
  EXPECT_EQ(f.atoms[0].angular_velocity.z, 30.0);
  EXPECT_EQ(f.atoms[1].radius, 0.0021);
  // columns in another order, velocities absent
  const std::string other = testing::TempDir() + "/other.dump";
  std::ofstream(other) << "ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                          "ITEM: ATOMS radius z y x id\n0.002 0.3 0.2 0.1 5\n0.002 0.6 0.5 0.4 2\n";
  auto o = read_liggghts_dump(other);
  ASSERT_TRUE(o.ok()) << o.status().message;
  EXPECT_EQ(o->front().atoms[0].id, 2u);  // sorted by id
  EXPECT_EQ(o->front().atoms[0].position.x, 0.4);
  EXPECT_EQ(o->front().atoms[1].velocity.x, 0.0);
  const std::string bad = testing::TempDir() + "/bad.dump";
  std::ofstream(bad) << "ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                        "ITEM: ATOMS id x y z radius\n1 0 0 0 0.002\n2 0 zero 0 0.002\n";
  auto b = read_liggghts_dump(bad);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message.find("bad.dump':11: expected 5 numbers"), std::string::npos) << b.status().message;
  std::ofstream(bad) << "ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                        "ITEM: ATOMS id x y z\n1 0 0 0\n";
  b = read_liggghts_dump(bad);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message.find("no 'radius' column"), std::string::npos) << b.status().message;
}

}  // namespace
}  // namespace spheronizer
