// Rolling resistance (kernels/laws/rolling.inl, LIGGGHTS 3.8's `rolling_friction` cdt, epsd,
// epsd2) against the peer and against mechanics:
// - a sphere rolling (or sliding) on a plane stops where LIGGGHTS 3.8 (Debian `liggghts`) stops it,
//   same deck (bench/peer/laws/in.roll, its figures in bench/peer/laws/liggghts_rolling_summary.txt);
// - on an incline a sphere with a rolling spring (epsd, epsd2) stays when tan(theta) < mu_r and
//   rolls when above, with the acceleration of a constant resisting torque mu_r r F_n,
//   a = 5/7 g (sin(theta) - mu_r cos(theta));
// - a pair's torques at one step equal the formulas, opposite on the two spheres, as LIGGGHTS';
// - switched off, nothing changes (OracleGolden); switched on, every path and thread count gives
//   the reference bits (RollingResistance.EveryPathAndThreadCountGivesTheReferenceBits).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../../bench/scenes.hpp"
#include "../support/scenes.hpp"

namespace dem::test {
namespace {

// The deck's sphere and material: r = 2 mm, rho = 1500, Y = 5e6 Pa, nu = 0.3, e = 0.5, mu = 0.5,
// mu_r = 0.05, eta_r = 0.3, v_c = 0.1 m/s, dt = 1e-5 s (LIGGGHTS' hooke law: kn = 682.665 N/m on the wall).
const char* kernels_name(RollingModel m) {
  return m == RollingModel::cdt     ? "cdt"
         : m == RollingModel::epsd  ? "epsd"
         : m == RollingModel::epsd2 ? "epsd2"
                                    : "none";
}

constexpr double kR = 0.002, kRho = 1500.0, kDt = 1e-5, kMuR = 0.05, kEtaR = 0.3;

ContactLaw deck_law(RollingModel model) {
  ContactLaw l = liggghts_hooke_law(5e6, 0.3, 5e6, 0.3, 0.5, 0.5, 0.1);
  l.rolling = model;
  l.rolling_friction = kMuR;
  l.rolling_damping = kEtaR;
  return l;
}

struct Roll {
  double x_end, v_end, v_half;  ///< x, v_x at the end; v_x at half the time
};

/// One sphere on the plane z = 0 under gravity g (tilted for an incline), from the static overlap
/// the deck starts at, with velocity (v, 0, 0) and spin (0, w, 0); x after `seconds`.
Roll roll_on_plane(RollingModel model, double v, double w, double seconds, Vec3 g = {0, 0, -9.81},
                   KernelPath path = KernelPath::reference, int threads = 1) {
  WorldConfig c;
  c.domain_min = {-0.5, -0.5, -0.01};
  c.domain_max = {0.5, 0.5, 0.1};
  c.gravity = g;
  c.time_step = kDt;
  c.kernel_path = path;
  c.thread_count = threads;
  World world = must(World::create(c));
  MaterialDef m;
  m.density = kRho;
  m.contact = deck_law(model);
  const MaterialId id = must(world.add_material(m));
  must(world.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, id}));
  must(world.add_sphere({{0, 0, 0.0019992776777}, kR, {v, 0, 0}, {0, w, 0}, id}));
  const std::uint64_t steps = static_cast<std::uint64_t>(std::llround(seconds / kDt));
  StepStatus s = world.advance_steps(steps / 2);
  const double v_half = world.particles().vel_x[0];
  if (s.ok()) s = world.advance_steps(steps - steps / 2);
  if (!s.ok()) throw std::runtime_error(s.status.message);
  const ParticleView p = world.particles();
  return {p.pos_x[0], p.vel_x[0], v_half};
}

// LIGGGHTS 3.8, bench/peer/laws/in.roll, x at 0.4 s (its dump: 6 significant digits): rolling
// start (v 0.1 m/s, w 50 rad/s) and sliding start (v 0.1, w 0). The models part by 2e-5 to 1.9 %
// (epsd's dashpot acts before its spring has built up; the sliding phase and the rocking at the
// stop differ); ours lands within 5e-5 relative of the peer's (seen: 1e-7 to 3.7e-5; the dump's
// rounding alone is 4e-6). That needs the set-up evaluation to leave every spring as it is: with
// one increment there the sliding starts ended 0.06-0.2 % further and epsd's rolling start 0.27 %.
TEST(RollingResistance, SphereOnAPlaneStopsWhereLiggghtsStopsIt) {
  struct Case {
    RollingModel model;
    const char* name;
    double w, liggghts_x;
  };
  for (const Case c : {Case{RollingModel::cdt, "cdt rolling", 50.0, 0.0142688},
                       Case{RollingModel::epsd, "epsd rolling", 50.0, 0.0140097},
                       Case{RollingModel::epsd2, "epsd2 rolling", 50.0, 0.0142685},
                       Case{RollingModel::cdt, "cdt sliding", 0.0, 0.0073644},
                       Case{RollingModel::epsd, "epsd sliding", 0.0, 0.0072237},
                       Case{RollingModel::epsd2, "epsd2 sliding", 0.0, 0.0073645}}) {
    const Roll r = roll_on_plane(c.model, 0.1, c.w, 0.4);
    std::printf("[rolling] %-14s x(0.4 s) = %.7f m, LIGGGHTS %.7f m (%+.2e relative), v = %.2e m/s\n", c.name, r.x_end,
                c.liggghts_x, r.x_end / c.liggghts_x - 1.0, r.v_end);
    EXPECT_NEAR(r.x_end / c.liggghts_x, 1.0, 5e-5) << c.name;
  }
  // without rolling resistance the sphere keeps rolling: 0.1 m/s for 0.4 s, to 0.1 %
  EXPECT_NEAR(roll_on_plane(RollingModel::none, 0.1, 50.0, 0.4).x_end, 0.04, 4e-5);
}

// Incline by tilted gravity, theta from tan(theta) = 0.8 mu_r (stays) and 1.25 mu_r (rolls), from
// rest. Staying: the spring holds the sphere within the elastic rolling angle mu_r r F_n / kr
// (epsd: 1 / (2.25 kn mu_r r) = 9e-3 rad; epsd2: mu_r / kn = 7e-5 rad): the centre moves less than
// r times that. Rolling: once the spring is at its cap the torque is the constant mu_r r F_n, so
// the acceleration between 0.1 and 0.2 s is a = 5/7 g (sin - mu_r cos), to the contact's 1e-3
// (overlap / r): 0.5 %.
TEST(RollingResistance, SphereOnAnInclineStaysBelowMuRAndRollsAbove) {
  const double g = 9.81, t = 0.2;
  auto tilted = [&](double ratio) {
    const double theta = std::atan(ratio * kMuR);
    return Vec3{g * std::sin(theta), 0, -g * std::cos(theta)};
  };
  auto expected_a = [&](double ratio) {
    const double theta = std::atan(ratio * kMuR);
    return 5.0 / 7.0 * g * (std::sin(theta) - kMuR * std::cos(theta));
  };
  for (const RollingModel model : {RollingModel::epsd, RollingModel::epsd2, RollingModel::cdt}) {
    const char* name = kernels_name(model);
    const Roll stays = roll_on_plane(model, 0.0, 0.0, t, tilted(0.8));
    const Roll rolls = roll_on_plane(model, 0.0, 0.0, t, tilted(1.25));
    const double a = (rolls.v_end - rolls.v_half) / (0.5 * t);
    std::printf(
        "[incline] %-5s tan = 0.8 mu_r: x(0.2 s) = %.3e m; tan = 1.25 mu_r: a = %.5f m/s^2 (5/7 g (sin - "
        "mu_r cos) = %.5f)\n",
        name, stays.x_end, a, expected_a(1.25));
    EXPECT_NEAR(a / expected_a(1.25), 1.0, 5e-3) << name;
    // cdt holds no angle: below mu_r it only stops the rolling and chatters about rest (as LIGGGHTS')
    const double held = model == RollingModel::epsd ? 9e-3 : model == RollingModel::epsd2 ? 1e-4 : 5e-3;
    EXPECT_LT(std::abs(stays.x_end), kR * held) << name;
  }
  // without rolling resistance it rolls at 5/7 g sin(theta)
  const Roll free = roll_on_plane(RollingModel::none, 0.0, 0.0, t, tilted(0.8));
  EXPECT_NEAR((free.v_end - free.v_half) / (0.5 * t) / (5.0 / 7.0 * g * std::sin(std::atan(0.8 * kMuR))), 1.0, 5e-3);
}

// LIGGGHTS' pair check (bench/peer/laws/in.pair_roll): two spheres overlapping by 1e-5 m along x,
// w_1 = (0, 50, 0), w_2 = (0, -30, 0), mu = 0, no gravity. Sphere 1's rolling torque after one
// step, from the formulas (R* = 1 mm, kn = 450.391 N/m, w_r = 80 rad/s): cdt -mu_r kn delta R* =
// -2.2499e-7 N m, LIGGGHTS -2.249938e-7; epsd -(kr dt w_r + C_r w_r), I_r = 0.7 m r^2, LIGGGHTS
// -9.071264e-7; epsd2 capped at -mu_r R* |F_n|, LIGGGHTS -2.229398e-7. Sphere 2 gets the opposite.
// Both evaluate the force once before the first step without turning the spring, then once per
// step: the same torque to 1e-5 (the peer's log prints 7 digits), 3e-6 seen.
TEST(RollingResistance, PairTorquesAreTheFormulasAndOppositeAsLiggghts) {
  struct Case {
    RollingModel model;
    double liggghts, tolerance;
  };
  for (const Case c : {Case{RollingModel::cdt, -2.249938e-7, 1e-5}, Case{RollingModel::epsd, -9.071264e-7, 1e-5},
                       Case{RollingModel::epsd2, -2.229398e-7, 1e-5}}) {
    WorldConfig cfg;
    cfg.domain_min = {-0.1, -0.1, -0.1};
    cfg.domain_max = {0.1, 0.1, 0.1};
    cfg.gravity = {0, 0, 0};
    cfg.time_step = kDt;
    World w = must(World::create(cfg));
    MaterialDef m;
    m.density = kRho;
    m.contact = deck_law(c.model);
    m.contact.friction = 0.0;
    const MaterialId id = must(w.add_material(m));
    must(w.add_sphere({{0, 0, 0}, kR, {}, {0, 50, 0}, id}));
    must(w.add_sphere({{2 * kR - 1e-5, 0, 0}, kR, {}, {0, -30, 0}, id}));
    ASSERT_TRUE(w.advance_steps(1).ok());
    const auto contacts = w.contacts();
    ASSERT_EQ(contacts.size(), 1u);
    const ContactView& v = contacts[0];
    std::printf("[pair] %s: torque on a %.7e N m (LIGGGHTS %.7e)\n", kernels_name(c.model), v.rolling_torque.y,
                c.liggghts);
    EXPECT_NEAR(v.rolling_torque.y / c.liggghts, 1.0, c.tolerance);
    EXPECT_EQ(v.rolling_torque.x, 0.0);
    EXPECT_EQ(v.rolling_torque.z, 0.0);
    // opposite torques on equal spheres: the sum of the spins stays over a step (from the second
    // on: at the set-up evaluation LIGGGHTS' tangential dashpot acts once although mu = 0, as
    // its check notes, and so does ours with the same law; from then on the spring slips at 0)
    const double before = w.particles().omega_y[0] + w.particles().omega_y[1];
    const double relative = w.particles().omega_y[0] - w.particles().omega_y[1];
    ASSERT_TRUE(w.advance_steps(1).ok());
    const ParticleView p = w.particles();
    EXPECT_NEAR(p.omega_y[0] + p.omega_y[1], before, 1e-12);
    EXPECT_LT(p.omega_y[0] - p.omega_y[1], relative);  // the rolling torque slows the relative spin
  }
}

}  // namespace
}  // namespace dem::test

namespace dem::test {
namespace {

// Friction per material pair: two pellets sliding (v0 = 0.1 m/s, no spin) on two planes of two
// wall materials in one world, mu = 0.2 and 0.6 (set_contact_law), while the pellets' own law keeps
// mu = 1 (two disks side by side). Each slides until it rolls: t* = 2 v0 / (7 mu g), v = 5/7 v0 (Coulomb sliding on a
// plane); the slip ends within 1 % of t* (seen 0.07 % and 0.4 %: the tangential spring's elastic stage is a few steps,
// a larger part of the shorter slide).
TEST(PerPairLaws, EachPelletSlidesUntilItsOwnWallsFrictionLetsItRoll) {
  WorldConfig c;
  c.domain_min = {-0.5, -0.5, -0.5};
  c.domain_max = {0.5, 0.5, 0.5};
  World w = must(World::create(c));
  MaterialDef pellet;
  pellet.contact.friction = 1.0;
  const MaterialId p = must(w.add_material(pellet));
  const MaterialId slippery = must(w.add_material({}));
  const MaterialId rough = must(w.add_material({}));
  ContactLaw low, high;
  low.friction = 0.2;
  high.friction = 0.6;
  must(w.set_contact_law(p, slippery, low));
  must(w.set_contact_law(p, rough, high));
  must(w.add_disk_wall({{0, 0, 0}, {0, 0, 1}, 0.05, 0.0, {}, slippery}));  // under the first pellet
  must(w.add_disk_wall({{0.2, 0, 0}, {0, 0, 1}, 0.05, 0.0, {}, rough}));   // beside it, under the second
  const double r = kRadius, v0 = 0.1, g = 9.81, rest = pellet_mass() * g / kLoad;
  must(w.add_sphere({{0, 0, r - rest}, r, {v0, 0, 0}, {}, p}));
  must(w.add_sphere({{0.2, 0, r - rest}, r, {v0, 0, 0}, {}, p}));
  double rolled[2] = {0, 0};
  while (w.time() < 0.05) {
    must(w.advance_steps(1).status);
    const ParticleView q = w.particles();
    for (std::size_t i = 0; i < 2; ++i) {
      const std::size_t k = static_cast<std::size_t>(w.index_of(ParticleId{static_cast<std::uint32_t>(i)}));
      if (rolled[i] == 0 && q.vel_x[k] - q.omega_y[k] * r < 1e-4 * v0) rolled[i] = w.time();
    }
  }
  for (int i = 0; i < 2; ++i) {
    const double mu = i == 0 ? 0.2 : 0.6, expected = 2 * v0 / (7 * mu * g);
    std::printf("[per pair] mu %.1f: rolling from %.5f s (2 v0 / (7 mu g) = %.5f s)\n", mu, rolled[i], expected);
    EXPECT_NEAR(rolled[i] / expected, 1.0, 0.01) << "mu " << mu;
  }
}

}  // namespace
}  // namespace dem::test
