// "The embedding API never prints, throws or aborts" (README, status.hpp, config.hpp `log`):
// every bad-input and failure path of the public API runs with file descriptors 1 and 2
// redirected to files (so C stdio, iostreams and direct write(2) are all caught), and afterwards
// nothing was written there, no exception left a call, each call reported its error as a value,
// and warnings reached only the log callback (or World::warnings() when there is none).
// Result::value() on an error aborts by design (a documented precondition, result_test.cpp).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"
#include "world_test_access.hpp"

namespace dem::test {
namespace {

/// Redirects fds 1 and 2 to temporary files until text() is called.
class CapturedOutput {
 public:
  CapturedOutput() {
    std::fflush(nullptr);
    std::cout.flush();
    std::cerr.flush();
    for (int k = 0; k < 2; ++k) {
      file_[k] = std::tmpfile();
      saved_[k] = dup(k + 1);
      dup2(fileno(file_[k]), k + 1);
    }
  }
  /// Restores fds 1 and 2 and returns what was written to them.
  std::string text() {
    std::fflush(nullptr);
    std::cout.flush();
    std::cerr.flush();
    std::string out;
    for (int k = 0; k < 2; ++k) {
      dup2(saved_[k], k + 1);
      close(saved_[k]);
      std::rewind(file_[k]);
      for (int c = std::fgetc(file_[k]); c != EOF; c = std::fgetc(file_[k])) out.push_back(static_cast<char>(c));
      std::fclose(file_[k]);
    }
    return out;
  }

 private:
  std::FILE* file_[2] = {nullptr, nullptr};
  int saved_[2] = {-1, -1};
};

/// Runs every failing call of the API once; returns how many reported an error as a value.
int failing_calls(bool with_log, std::vector<std::string>& logged, std::vector<std::string>& warnings) {
  int errors = 0;
  auto error = [&](bool failed) { errors += failed ? 1 : 0; };
  WorldConfig cfg;
  if (with_log) cfg.log = [&](LogLevel, std::string_view text) { logged.emplace_back(text); };
  {  // configurations
    WorldConfig c = cfg;
    c.skin = 5.0;
    error(!World::create(c).ok());
    c = cfg;
    c.domain_min.x = NAN;
    error(!World::create(c).ok());
    c = cfg;
    c.thread_count = 0;
    error(!World::create(c).ok());
    ::setenv("DEM_ISA", "mmx", 1);
    error(!World::create(cfg).ok());
    ::unsetenv("DEM_ISA");
  }
  World w = std::move(World::create(cfg)).value();
  error(!w.advance_steps(10).ok());  // the automatic time step needs particles
  MaterialDef bad;
  bad.contact.restitution = 1.5;
  error(!w.add_material(bad).ok());
  const MaterialId m = std::move(w.add_material({})).value();
  error(!w.add_plane_wall({{0, 0, 0}, {0, 0, 0}, {}, m}).ok());
  error(!w.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, -1.0, 0.1, 0.0, m}).ok());
  error(!w.add_disk_wall({{0, 0, 0}, {0, 0, 1}, 0.0, 0.0, {}, m}).ok());
  HatchedPlateDef plate;
  plate.radius = -1.0;
  error(!w.add_hatched_plate(plate).ok());
  MeshWallDef mesh;
  mesh.stl_path = "/nonexistent/dem_silence.stl";
  error(!w.add_mesh_wall(mesh).ok());
  const Vec3 tri[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::uint32_t out_of_range[3] = {0, 1, 7};
  MeshWallDef arrays;
  arrays.vertices = tri;
  arrays.vertex_count = 3;
  arrays.triangles = out_of_range;
  arrays.triangle_count = 1;
  error(!w.add_mesh_wall(arrays).ok());
  error(!w.add_sphere({{0, 0, 2.0}, 0.001, {}, {}, m}).ok());
  error(!w.add_sphere({{0, 0, 0}, 0.001, {}, {}, MaterialId{9}}).ok());
  const std::vector<Vec3> pos(2);
  const std::vector<double> radii(3, 0.001);
  error(!w.add_spheres(pos, radii, m).ok());
  error(!w.set_velocity(ParticleId{99}, {}, {}).ok());
  error(!w.set_contact_law(m, MaterialId{5}, {}).ok());
  error(!w.set_wall_velocity(WallId{42}, {0, 0, 1}).ok());
  error(!w.set_wall_angular_velocity(WallId{42}, 1.0).ok());
  error(!w.advance(-1.0).ok());
  std::stringstream garbage("not a state");
  error(!w.read_state(garbage).ok());
  {  // a stream that cannot be written
    std::ofstream closed;
    error(!w.write_state(closed).ok());
  }
  {  // an initial overlap deeper than half the radius, refused at the first advance
    World o = std::move(World::create(cfg)).value();
    const MaterialId mo = std::move(o.add_material({})).value();
    (void)o.add_sphere({{0, 0, 0}, kRadius, {}, {}, mo});
    (void)o.add_sphere({{0.001, 0, 0}, kRadius, {}, {}, mo});
    error(!o.advance_steps(1).ok());
  }
  {  // a time step below 3 steps per quarter-period is refused; below 8 it warns (log only)
    WorldConfig c = cfg;
    c.time_step = 4e-5;
    World coarse = std::move(World::create(c)).value();
    const MaterialId mc = std::move(coarse.add_material({})).value();
    (void)coarse.add_sphere({{0, 0, 0}, kRadius, {}, {}, mc});
    error(!coarse.advance_steps(1).ok());
    c.time_step = 1.856e-5;
    World warned = std::move(World::create(c)).value();
    const MaterialId mw = std::move(warned.add_material({})).value();
    (void)warned.add_sphere({{0, 0, 0}, kRadius, {}, {}, mw});
    (void)warned.advance_steps(1);
    for (const std::string& s : warned.warnings()) warnings.push_back(s);
  }
  {  // two materials of different contact models without a law for their pair
    World mixed = std::move(World::create(cfg)).value();
    const MaterialId a = std::move(mixed.add_material({})).value();
    MaterialDef hooke;
    hooke.contact = liggghts_hooke_law(3e6, 0.3, 3e6, 0.3, 0.25, 1.0);
    const MaterialId b = std::move(mixed.add_material(hooke)).value();
    (void)mixed.add_sphere({{0, 0, 0}, kRadius, {}, {}, a});
    (void)mixed.add_sphere({{0.02, 0, 0}, kRadius, {}, {}, b});
    error(!mixed.advance_steps(1).ok());
  }
  {  // a non-finite state (injected) stops the advance
    World nan = std::move(World::create(cfg)).value();
    const MaterialId mn = std::move(nan.add_material({})).value();
    (void)nan.add_sphere({{0, 0, 0}, kRadius, {}, {}, mn});
    (void)nan.advance_steps(1);
    detail::WorldTestAccess::impl(nan).store.vel_x[0] = std::numeric_limits<double>::quiet_NaN();
    error(!nan.advance_steps(5).ok());
  }
  // queries on a world that has nothing: no error, no output
  (void)w.contacts();
  (void)w.index_of(ParticleId{12345});
  (void)w.overlap_statistics();
  (void)w.kernel_path_name();
  for (const std::string& s : w.warnings()) warnings.push_back(s);
  return errors;
}

constexpr int kFailingCalls = 26;  // the error(...) lines above

TEST(Silence, NoFailingCallPrintsOrThrowsWithOrWithoutALogCallback) {
  for (bool with_log : {false, true}) {
    std::vector<std::string> logged, warnings;
    int errors = -1;
    bool threw = false;
    CapturedOutput capture;
    try {
      errors = failing_calls(with_log, logged, warnings);
    } catch (...) {
      threw = true;
    }
    const std::string printed = capture.text();
    EXPECT_EQ(printed, "") << (with_log ? "with" : "without") << " a log callback";
    EXPECT_FALSE(threw);
    EXPECT_EQ(errors, kFailingCalls);  // every failure came back as a value
    // the coarse-step warning (3.75 steps per quarter-period): in warnings(), and in the log if set
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("3.75"), std::string::npos) << warnings[0];
    if (with_log) {
      ASSERT_EQ(logged.size(), 1u);
      EXPECT_EQ(logged[0], warnings[0]);
    } else {
      EXPECT_TRUE(logged.empty());
    }
  }
}

TEST(Silence, TheCaptureSeesWhatIsPrinted) {
  // the capture itself can fail: C stdio, iostreams and raw writes to fd 2 are all caught
  CapturedOutput capture;
  std::printf("a");
  std::cout << "b";
  std::cerr << "c";
  (void)!write(2, "d", 1);
  EXPECT_EQ(capture.text(), "abcd");
}

}  // namespace
}  // namespace dem::test
