// README: "tools/make_plate_stl.py hatched|flat FILE writes the same plates as STL ...; the analytic
// and the STL plate give the same contact forces to 1e-13 relative". Here the tool writes a real
// file, the engine reads it (add_mesh_wall from stl_path), and pellets run against both plates
// for many steps: normal and tangential forces and the contact torques, per particle, step by step.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

constexpr double kPlateRadius = 0.04, kOmega = 20.0;

struct PelletStart {
  Vec3 at, velocity;
  double radius;
};

// on a stud top near the axis and far out, over a groove, a crossing, a PS- pellet in a groove
// against a side, and one thrown across the studs (edges, sides, floor in turn)
const PelletStart kPellets[] = {
    {{0.0004, 0.0003, 0.0015 + kRadius - 2e-5}, {}, kRadius},
    {{0.0204, -0.0099, 0.0015 + kRadius - 2e-5}, {}, kRadius},
    {{-0.0125, 0.010, 0.0015 + 0.0017321 - 1e-5}, {}, kRadius},
    {{0.0125, 0.0125, 0.0015 + 0.0014142 - 1e-5}, {}, kRadius},
    {{-0.0015 - 0.0008 + 1e-5, -0.0153, 0.0009}, {-0.05, 0, 0}, 0.0008},
    {{-0.012, -0.02, 0.006}, {0.5, 0.1, -0.2}, kRadius},
};

World plate_world(const char* stl_path) {
  WorldConfig cfg;
  cfg.domain_min = {-0.06, -0.06, -0.02};
  cfg.domain_max = {0.06, 0.06, 0.1};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.friction = 0.5;
  mat.contact.normal_damping_ratio = 0.3;
  mat.contact.tangential_damping_ratio = 0.2;
  const MaterialId m = must(w.add_material(mat));
  if (stl_path) {
    MeshWallDef d;
    d.stl_path = stl_path;
    d.angular_velocity = kOmega;
    d.material = m;
    must(w.add_mesh_wall(d));
  } else {
    HatchedPlateDef d;
    d.radius = kPlateRadius;
    d.angular_velocity = kOmega;
    d.material = m;
    must(w.add_hatched_plate(d));
  }
  for (const PelletStart& p : kPellets) must(w.add_sphere({p.at, p.radius, p.velocity, {}, m}));
  return w;
}

/// Per particle: the sums of the normal forces F_n n, of the tangential forces, and of the
/// contact torques (r - delta/2) n x F_t (the lever arm of README's "contact point" row).
struct Sums {
  std::vector<Vec3> normal, tangential, torque;
  std::vector<int> contacts;
};
Sums sums(const World& w) {
  const std::size_t n = std::size(kPellets);
  Sums s{std::vector<Vec3>(n), std::vector<Vec3>(n), std::vector<Vec3>(n), std::vector<int>(n)};
  for (const ContactView& c : w.contacts()) {
    if (c.kind != ContactKind::particle_wall) continue;
    const std::size_t i = c.a.value;
    const double arm = kPellets[i].radius - 0.5 * c.overlap;
    const Vec3 t = c.tangential_force, nn = c.normal;
    s.normal[i] = {s.normal[i].x + c.normal_force * nn.x, s.normal[i].y + c.normal_force * nn.y,
                   s.normal[i].z + c.normal_force * nn.z};
    s.tangential[i] = {s.tangential[i].x + t.x, s.tangential[i].y + t.y, s.tangential[i].z + t.z};
    s.torque[i] = {s.torque[i].x + arm * (nn.y * t.z - nn.z * t.y), s.torque[i].y + arm * (nn.z * t.x - nn.x * t.z),
                   s.torque[i].z + arm * (nn.x * t.y - nn.y * t.x)};
    ++s.contacts[i];
  }
  return s;
}

double norm(const Vec3& v) { return std::hypot(v.x, v.y, v.z); }
double diff(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

struct Deviation {
  double normal = 0, tangential = 0, torque = 0;        // worst, relative to the particle's normal load
  double normal_m = 0, tangential_m = 0, torque_m = 0;  // worst difference / K1 (/ r for torques) [m]
  double position = 0;                                  // [m]
  int steps_compared = 0;
  bool same_contacts = true;
};

Deviation run_both(const std::string& stl, int steps) {
  World a = plate_world(nullptr), m = plate_world(stl.c_str());
  Deviation d;
  for (int k = 0; k < steps; ++k) {
    must(a.advance_steps(1).status);
    must(m.advance_steps(1).status);
    const Sums sa = sums(a), sm = sums(m);
    const ParticleView pa = a.particles(), pm = m.particles();
    for (std::size_t i = 0; i < std::size(kPellets); ++i) {
      d.same_contacts &= sa.contacts[i] == sm.contacts[i];
      const double fn = norm(sa.normal[i]);
      if (fn == 0) continue;
      // relative to the particle's normal load (the tangential force is at most mu times it, the
      // torque at most r times that)
      d.normal_m = std::max(d.normal_m, diff(sa.normal[i], sm.normal[i]) / kLoad);
      d.tangential_m = std::max(d.tangential_m, diff(sa.tangential[i], sm.tangential[i]) / kLoad);
      d.torque_m = std::max(d.torque_m, diff(sa.torque[i], sm.torque[i]) / (kLoad * kPellets[i].radius));
      d.normal = std::max(d.normal, diff(sa.normal[i], sm.normal[i]) / fn);
      d.tangential = std::max(d.tangential, diff(sa.tangential[i], sm.tangential[i]) / fn);
      d.torque = std::max(d.torque, diff(sa.torque[i], sm.torque[i]) / (kPellets[i].radius * fn));
      const auto ia = static_cast<std::size_t>(a.index_of(ParticleId{static_cast<std::uint32_t>(i)}));
      const auto im = static_cast<std::size_t>(m.index_of(ParticleId{static_cast<std::uint32_t>(i)}));
      d.position = std::max(d.position, std::hypot(pa.pos_x[ia] - pm.pos_x[im], pa.pos_y[ia] - pm.pos_y[im],
                                                   pa.pos_z[ia] - pm.pos_z[im]));
    }
    ++d.steps_compared;
  }
  return d;
}

void report(const char* kind, const Deviation& d) {
  std::printf(
      "[stl plate, %s] %d steps: worst normal, tangential, torque differences relative to the normal load "
      "%.2e, %.2e, %.2e; over K1 (over K1 r) %.2e, %.2e, %.2e m; positions %.2e m\n",
      kind, d.steps_compared, d.normal, d.tangential, d.torque, d.normal_m, d.tangential_m, d.torque_m, d.position);
}

std::string write_plate(const char* format) {
  const std::string path = "/tmp/dem_stl_plate_" + std::to_string(getpid()) + "_" + format + ".stl";
  const std::string cmd = std::string("python3 ") + DEM_SOURCE_DIR + "/tools/make_plate_stl.py hatched " + path +
                          " --radius " + std::to_string(1e3 * kPlateRadius) +
                          (std::string(format) == "ascii" ? " --ascii" : "") + " 2> /dev/null";
  return std::system(cmd.c_str()) == 0 ? path : std::string();
}

// The tool's ASCII file (metres, 12 significant digits: the plate's coordinates, multiples of
// 0.5 mm, are written exactly and read back to the nearest double, which the analytic plate's own
// arithmetic also gives, to an ulp) against the analytic plate, both turning at 20 rad/s, six
// pellets (stud tops, groove, crossing, a side, one thrown across the studs), 3000 steps (0.02 s).
// Both find the same contacts at every step, and the per-particle normal and tangential forces
// and contact torques agree to the rounding of the coordinates: each difference, as an overlap
// (force / K1, torque / (K1 r)), is a few ulps of the plate's largest coordinate at most (R =
// 40 mm: ulp 2^-57 m = 6.9e-18 m; measured 2.1e-18 m, and exactly one ulp with 1.2x the damping):
// asserted below 4 ulps (a coordinate's rounding in the file, in the rotation into the plate's
// frame, in the overlap's subtraction). README claimed "1e-13 relative": relative to a contact's
// own force that holds only for overlaps above ~0.3 mm (2.8e-17 m / 1e-13); at the 0.4 um
// overlap of a PS- pellet pushed by a stud it is 2e-12 (printed), so README states the rounding.
TEST(StlPlate, ToolsAsciiPlateGivesTheAnalyticPlatesForcesToRoundingOverManySteps) {
  const std::string stl = write_plate("ascii");
  if (stl.empty()) GTEST_SKIP() << "python3 tools/make_plate_stl.py failed (no python3?)";
  const Deviation d = run_both(stl, 3000);
  std::remove(stl.c_str());
  report("ascii", d);
  const double ulp = std::ldexp(1.0, std::ilogb(kPlateRadius) - 52);
  EXPECT_TRUE(d.same_contacts);
  EXPECT_LT(d.normal_m, 4 * ulp);
  EXPECT_LT(d.tangential_m, 4 * ulp);
  EXPECT_LT(d.torque_m, 4 * ulp);
}

// The tool's default binary file stores single-precision floats: the coordinates are rounded to
// half a float ulp (R = 40 mm: 2^-29 m = 1.9e-9 m), so the forces differ by K1 times that. On
// the same states (the first step) the differences as overlaps lie below one float ulp of R
// (3.7e-9 m; measured 4.3e-10 m, 8e-6 of these 10-20 um starting overlaps' forces, 1e-3 of a
// resting REF pellet's at 0.6 um). Over 3000 steps the trajectories part by that nm, and the
// forces' differences grow with them (printed; 1.4e-9 m here, 7e-8 m with 1.2x the damping): not
// asserted, the run's dynamics decide it.
TEST(StlPlate, ToolsBinaryPlateIsSinglePrecisionAndAgreesToItsRounding) {
  const std::string stl = write_plate("binary");
  if (stl.empty()) GTEST_SKIP() << "python3 tools/make_plate_stl.py failed (no python3?)";
  const Deviation first = run_both(stl, 1);
  report("binary, first step", first);
  report("binary, 3000 steps", run_both(stl, 3000));
  std::remove(stl.c_str());
  const double float_ulp = std::ldexp(1.0, std::ilogb(kPlateRadius) - 23);
  EXPECT_TRUE(first.same_contacts);
  EXPECT_LT(first.normal_m, float_ulp);
  EXPECT_LT(first.tangential_m, float_ulp);
  EXPECT_LT(first.torque_m, float_ulp);
  EXPECT_GT(first.normal_m, 1e3 * std::ldexp(1.0, std::ilogb(kPlateRadius) - 52));  // the floats' rounding
}

}  // namespace
}  // namespace dem::test
