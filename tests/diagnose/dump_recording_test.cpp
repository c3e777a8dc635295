// A recording from another engine's frames (issue 18): LIGGGHTS dump frames through the wall
// camera. Expected values are worked by hand from the atoms placed in the dump: which are seen
// (inside the sector, within the depth of view), their arc length, height and velocity
// components, which dump frame each camera frame takes, and the refusal of a missing frame.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "dump_recording.hpp"

namespace {

namespace fs = std::filesystem;
constexpr double kDt = 1e-4;

diagnose::CameraSpec camera(std::uint32_t frames) {
  diagnose::CameraSpec c;
  c.path = "camera.toml";
  c.sector_from_deg = -45, c.sector_to_deg = 45;
  c.wall_radius = 0.15;
  c.depth_of_view = 0.008;
  c.frame_interval = 20 * kDt;  // every 20 steps
  c.first_frame = 100 * kDt;    // from step 100 after the plate's start
  c.frames = frames;
  c.z_zero = diagnose::ZZero::groove_floor;
  return c;
}

/// Three atoms per frame: 1 seen at theta = 0 (4 mm from the wall), 2 outside the sector
/// (theta = 90 deg), 3 too deep (50 mm from the wall); atom 1 rises 1 mm per frame.
std::string write_dump(const std::vector<long>& timesteps) {
  const fs::path p = fs::temp_directory_path() / ("dem_dump_recording_" + std::to_string(::getpid()) + ".dump");
  std::ofstream f(p);
  int k = 0;
  for (long ts : timesteps) {
    f << "ITEM: TIMESTEP\n"
      << ts << "\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff ff\n-0.16 0.16\n-0.16 0.16\n"
      << "-0.005 0.25\nITEM: ATOMS id x y z vx vy vz omegax omegay omegaz radius\n";
    f << "1 0.146 0 " << 0.010 + 0.001 * k << " 0.3 1.2 -0.4 0 0 0 0.002\n";
    f << "2 0 0.146 0.010 0 0 0 0 0 0 0.002\n";
    f << "3 0.100 0 0.010 0 0 0 0 0 0 0.002\n";
    ++k;
  }
  return p.string();
}

TEST(DumpRecording, EachCameraFrameTakesTheDumpFrameAtItsTime) {
  // the plate started at step 50 of the dump's clock: camera frames at steps 150, 170, 190; the dump
  // also holds frames between them, which the camera skips
  const std::string dump = write_dump({140, 150, 160, 170, 180, 190});
  diagnose::DumpRecordingOptions o;
  o.dt = kDt;
  o.t_plate_start = 50 * kDt;
  o.z_offset = 0.0005;
  auto r = diagnose::record_from_liggghts_dump(dump, camera(3), o);
  fs::remove(dump);
  ASSERT_TRUE(r.ok()) << r.status().message;
  ASSERT_EQ(r->frames.size(), 3u);
  for (std::uint32_t k = 0; k < 3; ++k) {
    const diagnose::Frame& f = r->frames[k];
    EXPECT_NEAR(f.t, (100 + 20 * k) * kDt, 1e-15);
    ASSERT_EQ(f.seen.size(), 1u) << "frame " << k;  // atom 1 alone
    const diagnose::Seen& s = f.seen[0];
    EXPECT_NEAR(s.s, 0.15 * M_PI / 4, 1e-12);  // theta 0 is 45 deg from the sector's start, on the wall's arc
    // dump frames 1, 3, 5 (steps 150, 170, 190): atom 1 at z = 11, 13, 15 mm, plus the 0.5 mm offset
    EXPECT_NEAR(s.z, 0.0105 + 0.002 * k + 0.001, 1e-12);
    EXPECT_NEAR(s.u_theta, 1.2, 1e-12);  // at theta = 0, u_theta = v_y and u_r = v_x
    EXPECT_NEAR(s.u_r, 0.3, 1e-12);
    EXPECT_NEAR(s.u_z, -0.4, 1e-12);
    EXPECT_NEAR(s.depth, 0.004, 1e-12);
    EXPECT_EQ(s.track, 1);
  }
}

TEST(DumpRecording, AFrameTheDumpLacksIsRefusedWithItsTime) {
  const std::string dump = write_dump({150, 170});  // the third camera frame (step 190) is missing
  diagnose::DumpRecordingOptions o;
  o.dt = kDt;
  o.t_plate_start = 50 * kDt;
  auto r = diagnose::record_from_liggghts_dump(dump, camera(3), o);
  fs::remove(dump);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message.find("camera frame 2"), std::string::npos) << r.status().message;
  EXPECT_NE(r.status().message.find("no dump frame"), std::string::npos);
}

TEST(DumpRecording, BadInputIsRefused) {
  diagnose::DumpRecordingOptions o;
  o.dt = 0;
  auto a = diagnose::record_from_liggghts_dump("whatever.dump", camera(1), o);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message.find("time step"), std::string::npos);
  o.dt = kDt;
  auto b = diagnose::record_from_liggghts_dump("/nonexistent/frames.dump", camera(1), o);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message.find("/nonexistent/frames.dump"), std::string::npos);
}

}  // namespace
