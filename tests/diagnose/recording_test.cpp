// The recording reader (issue 18, Input): units from the headers, frames on the camera's clock,
// and every refusal naming file, line and reason. Expected values are the hand-converted inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "recording.hpp"

namespace {

namespace fs = std::filesystem;

const char* kCamera = R"([process]
ROT_rpm = 750
LOAD_g = 900
plate_start = "full speed from rest"

[camera]
sector_deg = [-15, 15]
wall_radius_mm = 150
depth_of_view_mm = 8
frame_interval_s = 0.01
first_frame_s = 2.0
frames = 4
z_zero = "groove_floor"
velocity_noise_abs_m_s = 0.02
velocity_noise_rel = 0.05
)";

const char* kPiv = R"(
[piv]
window_mm = 4
field_of_view_mm = { s = [0, 60], z = [0, 40] }
)";

struct Folder {
  fs::path dir;
  explicit Folder(const std::string& name) : dir(fs::path(testing::TempDir()) / ("rec_" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void write(const std::string& rel, const std::string& text) const {
    fs::create_directories((dir / rel).parent_path());
    std::ofstream(dir / rel) << text;
  }
  std::string path() const { return dir.string(); }
};

std::string read_error(const Folder& f) {
  auto r = diagnose::read_recording(f.path());
  EXPECT_FALSE(r.ok());
  return r.ok() ? std::string() : r.status().message;
}

TEST(Recording, TracksReadInTheirHeadersUnitsOnTheCamerasFrames) {
  Folder f("tracks_units");
  f.write("camera.toml", kCamera);
  // mm/s and m/s mixed, mm and m: the reader converts each column by its own header
  f.write("tracks.csv",
          "t [ms],s [mm],z [m],u_theta [mm/s],u_z [m/s],depth [mm],track\n"
          "2000,10.5,0.0125,1250,-0.2,3,7\n"
          "2000,20,0.004,900,0.1,1.5,8\n"
          "2030,30,0.02,1100,0,7.9,7\n");
  auto r = diagnose::read_recording(f.path());
  ASSERT_TRUE(r.ok()) << r.status().message;
  ASSERT_EQ(r->frames.size(), 4u);  // camera.frames, the empty ones included
  EXPECT_DOUBLE_EQ(r->frames[0].t, 2.0);
  EXPECT_DOUBLE_EQ(r->frames[3].t, 2.03);
  ASSERT_EQ(r->frames[0].seen.size(), 2u);
  EXPECT_TRUE(r->frames[1].seen.empty());
  EXPECT_TRUE(r->frames[2].seen.empty());
  ASSERT_EQ(r->frames[3].seen.size(), 1u);
  const diagnose::Seen& a = r->frames[0].seen[0];
  EXPECT_DOUBLE_EQ(a.s, 0.0105);
  EXPECT_DOUBLE_EQ(a.z, 0.0125);
  EXPECT_DOUBLE_EQ(a.u_theta, 1.25);
  EXPECT_DOUBLE_EQ(a.u_z, -0.2);
  EXPECT_DOUBLE_EQ(a.depth, 0.003);
  EXPECT_EQ(a.track, 7);
  EXPECT_TRUE(r->has_depth && r->has_track && !r->has_u_r && !r->has_radius);
  EXPECT_NEAR(r->camera.arc_length(), 0.150 * 30.0 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(r->camera.noise_abs, 0.02);
  EXPECT_DOUBLE_EQ(r->camera.noise_rel, 0.05);
  EXPECT_EQ(r->camera.z_zero, diagnose::ZZero::groove_floor);
  EXPECT_DOUBLE_EQ(r->camera.ramp_s, 0.0);
}

TEST(Recording, PivFramesDropInvalidAndEmptyVectors) {
  Folder f("piv");
  f.write("camera.toml", std::string(kCamera) + kPiv + "first_frame_number = 1\n");  // PIVlab counts from 1
  f.write("piv/frame_0001.txt",
          "s [mm]\tz [mm]\tu [m/s]\tv [m/s]\tvalid\n2\t2\t1.0\t0.1\t1\n6\t2\tNaN\tNaN\t0\n10\t2\t0.5\t0\t0\n");
  f.write("piv/frame_0003.txt", "s [mm]\tz [mm]\tu [mm/s]\tv [mm/s]\tvalid\n2\t6\t800\t-50\t1\n");
  auto r = diagnose::read_recording(f.path());
  ASSERT_TRUE(r.ok()) << r.status().message;
  EXPECT_EQ(r->kind, diagnose::RecordingKind::piv);
  ASSERT_EQ(r->frames.size(), 4u);
  ASSERT_EQ(r->frames[0].seen.size(), 1u);  // frame_0001 is frame 0
  EXPECT_TRUE(r->frames[1].seen.empty());
  ASSERT_EQ(r->frames[2].seen.size(), 1u);  // frame_0003: two intervals later
  EXPECT_DOUBLE_EQ(r->frames[2].seen[0].u_theta, 0.8);
  EXPECT_DOUBLE_EQ(r->frames[2].seen[0].u_z, -0.05);
  EXPECT_DOUBLE_EQ(r->frames[2].seen[0].z, 0.006);
}

TEST(Recording, WrittenAndReadBackIsTheSame) {
  Folder f("roundtrip");
  f.write("camera.toml", kCamera);
  f.write("tracks.csv",
          "t [s],s [mm],z [mm],u_theta [m/s],u_z [m/s],u_r [m/s],radius [mm]\n2.01,1.25,3.5,1.1,0.3,-0.01,2\n");
  auto r = diagnose::read_recording(f.path());
  ASSERT_TRUE(r.ok()) << r.status().message;
  Folder g("roundtrip_out");
  ASSERT_TRUE(diagnose::write_recording(*r, g.path()).ok());
  auto back = diagnose::read_recording(g.path());
  ASSERT_TRUE(back.ok()) << back.status().message;
  ASSERT_EQ(back->frames.size(), r->frames.size());
  ASSERT_EQ(back->frames[1].seen.size(), 1u);
  const diagnose::Seen &a = r->frames[1].seen[0], &b = back->frames[1].seen[0];
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.u_theta, b.u_theta);
  EXPECT_EQ(a.u_z, b.u_z);
  EXPECT_EQ(a.u_r, b.u_r);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(back->camera.frame_interval, r->camera.frame_interval);
  EXPECT_EQ(back->camera.sector_from_deg, r->camera.sector_from_deg);
}

TEST(Recording, RefusesNamingFileLineAndReason) {
  const std::string head = "t [s],s [mm],z [mm],u_theta [m/s],u_z [m/s]\n";
  {
    Folder f("bad_unit");
    f.write("camera.toml", kCamera);
    f.write("tracks.csv", "t [s],s [furlong],z [mm],u_theta [m/s],u_z [m/s]\n");
    const std::string m = read_error(f);
    EXPECT_NE(m.find("tracks.csv:1"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown unit [furlong]"), std::string::npos) << m;
  }
  {
    Folder f("no_unit");
    f.write("camera.toml", kCamera);
    f.write("tracks.csv", "t [s],s,z [mm],u_theta [m/s],u_z [m/s]\n");
    EXPECT_NE(read_error(f).find("column 's' has no unit"), std::string::npos);
  }
  {
    Folder f("columns_change");
    f.write("camera.toml", kCamera);
    f.write("tracks.csv", head + "2.0,1,1,1,0\n2.0,1,1,1\n");
    const std::string m = read_error(f);
    EXPECT_NE(m.find("tracks.csv:3"), std::string::npos) << m;
    EXPECT_NE(m.find("4 columns, the header has 5"), std::string::npos) << m;
  }
  {
    Folder f("backwards");
    f.write("camera.toml", kCamera);
    f.write("tracks.csv", head + "2.01,1,1,1,0\n2.0,1,1,1,0\n");
    const std::string m = read_error(f);
    EXPECT_NE(m.find("tracks.csv:3"), std::string::npos) << m;
    EXPECT_NE(m.find("goes back in time"), std::string::npos) << m;
  }
  {
    Folder f("off_clock");
    f.write("camera.toml", kCamera);
    f.write("tracks.csv", head + "2.005,1,1,1,0\n");
    EXPECT_NE(read_error(f).find("is not a frame time"), std::string::npos);
  }
  {
    Folder f("outside_arc");
    f.write("camera.toml", kCamera);
    f.write("tracks.csv", head + "2.0,100,1,1,0\n");  // the arc is 78.5 mm
    const std::string m = read_error(f);
    EXPECT_NE(m.find("tracks.csv:2"), std::string::npos) << m;
    EXPECT_NE(m.find("outside the sector's arc"), std::string::npos) << m;
  }
  {
    Folder f("sector");
    std::string cam = kCamera;
    cam.replace(cam.find("[-15, 15]"), 9, "[10, 400]");
    f.write("camera.toml", cam);
    f.write("tracks.csv", head);
    const std::string m = read_error(f);
    EXPECT_NE(m.find("camera.toml:7"), std::string::npos) << m;
    EXPECT_NE(m.find("at most 360 degrees apart"), std::string::npos) << m;
  }
  {
    Folder f("fov");
    std::string cam = std::string(kCamera) + kPiv;
    cam.replace(cam.find("s = [0, 60]"), 11, "s = [0, 90]");
    f.write("camera.toml", cam);
    f.write("tracks.csv", head);
    EXPECT_NE(read_error(f).find("outside the sector's arc"), std::string::npos);
  }
  {
    Folder f("unknown_key");
    f.write("camera.toml", std::string(kCamera) + "exposure_s = 0.001\n");
    f.write("tracks.csv", head);
    EXPECT_NE(read_error(f).find("unknown key 'camera.exposure_s'"), std::string::npos);
  }
  {
    Folder f("both");
    f.write("camera.toml", std::string(kCamera) + kPiv);
    f.write("tracks.csv", head);
    f.write("piv/frame_0000.txt", "s [mm]\tz [mm]\tu [m/s]\tv [m/s]\n");
    EXPECT_NE(read_error(f).find("both tracks.csv and piv/"), std::string::npos);
  }
  {
    Folder f("piv_columns");
    f.write("camera.toml", std::string(kCamera) + kPiv);
    f.write("piv/frame_0000.txt", "s [mm]\tz [mm]\tu [m/s]\tv [m/s]\tvalid\n");
    f.write("piv/frame_0001.txt", "s [mm]\tz [mm]\tu [m/s]\tv [m/s]\n");
    const std::string m = read_error(f);
    EXPECT_NE(m.find("frame_0001.txt:1"), std::string::npos) << m;
  }
  {
    Folder f("piv_beyond");
    f.write("camera.toml", std::string(kCamera) + kPiv);
    f.write("piv/frame_0004.txt", "s [mm]\tz [mm]\tu [m/s]\tv [m/s]\n");  // frames 0-3
    const std::string m = read_error(f);
    EXPECT_NE(m.find("frame_0004.txt: frame number 4 lies outside the camera's frames 0 to 3"), std::string::npos) << m;
  }
  {
    Folder f("piv_xy");
    f.write("camera.toml", std::string(kCamera) + kPiv);
    f.write("piv/frame_0000.txt", "x [mm]\ty [mm]\tu [m/s]\tv [m/s]\n");  // image axes: orientation unknown
    EXPECT_NE(read_error(f).find("unknown column 'x [mm]'"), std::string::npos);
  }
  {
    Folder f("ramp");
    std::string cam = kCamera;
    cam.replace(cam.find("full speed from rest"), 20, "ramp over a while");
    f.write("camera.toml", cam);
    f.write("tracks.csv", head);
    EXPECT_NE(read_error(f).find("a ramp needs its duration"), std::string::npos);
  }
}

TEST(Recording, RampDurationIsRead) {
  Folder f("ramp_ok");
  std::string cam = kCamera;
  cam.replace(cam.find("full speed from rest"), 20, "linear ramp 1.5 s");
  f.write("camera.toml", cam);
  f.write("tracks.csv", "t [s],s [mm],z [mm],u_theta [m/s],u_z [m/s]\n");
  auto r = diagnose::read_recording(f.path());
  ASSERT_TRUE(r.ok()) << r.status().message;
  EXPECT_DOUBLE_EQ(r->camera.ramp_s, 1.5);
}

TEST(Recording, CameraMustLookAtTheVesselsWall) {
  Folder f("vessel");
  f.write("camera.toml", std::string(kCamera) + kPiv);
  auto c = diagnose::read_camera((f.dir / "camera.toml").string());
  ASSERT_TRUE(c.ok()) << c.status().message;
  EXPECT_TRUE(diagnose::check_against_vessel(*c, 0.150, 0.240).ok());
  const dem::Status wide = diagnose::check_against_vessel(*c, 0.200, 0.240);
  EXPECT_NE(wide.message.find("is not the vessel's wall"), std::string::npos) << wide.message;
  EXPECT_FALSE(diagnose::check_against_vessel(*c, 0.150, 0.030).ok());  // the view reaches above a 30 mm lid
}

}  // namespace
