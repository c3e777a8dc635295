// README and header claims that had no test of their own: the default mixing of two materials'
// laws, the automatic time step's two branches and its smallest-pair rule, the tangential spring's
// rotation into the contact plane and its dashpot zeta_t, a translating wall's velocity in the
// contact, and the hatched plate's orientation and angle continuity under a speed change.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"
#include "pass_args.hpp"

namespace dem::test {
namespace law {  // the law parts of one contact, as the reference path includes them
using kernels::LawRecord;
#include "scalar_ops.inl"
#include "laws/all.inl"
/// The seed's law as the walton_braun model composes it: the normal part, then the tangential.
struct LawLanes {
  WaltonBraunNormalLanes<double> normal;
  CundallStrackLanes<double> tangential;
};
inline ContactForce<double> walton_braun_contact(const LawLanes& p, const ContactKinematics<double>& k,
                                                 ContactHistory<double>& h, double dt) {
  const NormalForce<double> n = walton_braun_normal(p.normal, k, h);
  ContactForce<double> f;
  f.normal = n.force;
  f.approach_speed = n.approach_speed;
  cundall_strack_tangential(p.tangential, k, h, n, dt, f);
  return f;
}
}  // namespace law
namespace {

constexpr double kG = 9.81;
double mass_of(double r) { return kDensity * 4.0 / 3.0 * M_PI * r * r * r; }

// ---- mixed materials: "the mean of both materials' laws unless set_contact_law says otherwise" ----

struct MixedTrace {
  double k_load_worst = 0, k_unload_worst = 0, friction_worst = 0;  // relative deviations
  int loading = 0, unloading = 0, sliding = 0;
};

/// An oblique head-on pair impact of a sphere of material a on one of material b (no gravity),
/// sliding throughout (tangential speed 5x the normal one): every force evaluation is checked
/// against the expected K1, K2 = K1 / e^2 and mu.
MixedTrace mixed_pair(const ContactLaw& la, const ContactLaw& lb, const ContactLaw* override_law, double k1, double e,
                      double mu) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  World w = must(World::create(cfg));
  const MaterialId a = must(w.add_material({kDensity, la}));
  const MaterialId b = must(w.add_material({kDensity, lb}));
  if (override_law) must(w.set_contact_law(a, b, *override_law));
  // touching (0.1 um overlap), so that the shear does not carry them past each other first
  must(w.add_sphere({{0, 0, -kRadius + 5e-8}, kRadius, {0.25, 0, 0.05}, {}, a}));
  must(w.add_sphere({{0, 0, kRadius - 5e-8}, kRadius, {-0.25, 0, -0.05}, {}, b}));
  MixedTrace out;
  const double k2 = k1 / (e * e);
  for (int k = 0; k < 20000; ++k) {
    must(w.advance_steps(1).status);
    const auto cs = w.contacts();
    if (cs.empty()) {
      if (out.loading) break;
      continue;
    }
    const ContactView& c = cs.front();
    if (c.normal_force <= 0) continue;
    if (c.overlap >= c.overlap_max) {
      out.k_load_worst = std::max(out.k_load_worst, std::abs(c.normal_force / (k1 * c.overlap) - 1));
      ++out.loading;
    } else {
      const double delta_0 = c.overlap_max * (1 - k1 / k2);
      out.k_unload_worst = std::max(out.k_unload_worst, std::abs(c.normal_force / (k2 * (c.overlap - delta_0)) - 1));
      ++out.unloading;
    }
    const double ft = std::hypot(c.tangential_force.x, c.tangential_force.y, c.tangential_force.z);
    out.friction_worst = std::max(out.friction_worst, std::abs(ft / (mu * c.normal_force) - 1));
    ++out.sliding;
  }
  return out;
}

// Material a: K1 800, e 0.25, mu 0.4; b: K1 2000, e 0.5, mu 1.0. Their mean: K1 1400, e 0.375
// (K2 = 1400 / 0.375^2 = 9956), mu 0.7; every force evaluation of the a-b contact on that law to
// rounding (1e-12). set_contact_law(a, b) replaces it (K1 1000, e 0.8, mu 0.3).
TEST(ContactClaims, MixedMaterialsUseTheMeanOfBothLawsUnlessSetContactLawSaysOtherwise) {
  ContactLaw la, lb;
  la.k_load = 800, la.restitution = 0.25, la.friction = 0.4;
  lb.k_load = 2000, lb.restitution = 0.5, lb.friction = 1.0;
  const MixedTrace mean = mixed_pair(la, lb, nullptr, 1400.0, 0.375, 0.7);
  std::printf("[mixed] mean law: %d loading, %d unloading evaluations; worst K1 %.1e, K2 %.1e, mu %.1e\n", mean.loading,
              mean.unloading, mean.k_load_worst, mean.k_unload_worst, mean.friction_worst);
  EXPECT_GE(mean.loading, 10);
  EXPECT_GE(mean.unloading, 3);
  EXPECT_EQ(mean.sliding, mean.loading + mean.unloading);
  EXPECT_LT(mean.k_load_worst, 1e-12);
  EXPECT_LT(mean.k_unload_worst, 1e-12);
  EXPECT_LT(mean.friction_worst, 1e-12);
  ContactLaw set;
  set.k_load = 1000, set.restitution = 0.8, set.friction = 0.3;
  const MixedTrace over = mixed_pair(la, lb, &set, 1000.0, 0.8, 0.3);
  EXPECT_GE(over.loading, 10);
  EXPECT_GE(over.unloading, 3);
  EXPECT_LT(over.k_load_worst, 1e-12);
  EXPECT_LT(over.k_unload_worst, 1e-12);
  EXPECT_LT(over.friction_worst, 1e-12);
}

// ---- the automatic time step ----

double automatic_step(const ContactLaw& law, std::initializer_list<double> radii, double steps_per_quarter) {
  WorldConfig cfg;
  cfg.steps_per_quarter_period = steps_per_quarter;
  World w = must(World::create(cfg));
  const MaterialId m = must(w.add_material({kDensity, law}));
  double x = -0.1;
  for (double r : radii) {
    must(w.add_sphere({{x, 0, 0}, r, {}, {}, m}));
    x += 0.02;
  }
  return w.time_step();
}

// README "time step": the stiffest quarter-period, the unloading K2 branch pi/2 sqrt(m_eff/K2) or
// the tangential-rotational mode pi/2 / sqrt(3.5 kt / m_eff), of the smallest particle pair
// (m_eff = m_min / 2, the two lightest spheres' pair, whatever the sizes present), divided by
// steps_per_quarter_period. By hand, exact to rounding (1e-14).
TEST(ContactClaims, AutomaticTimeStepIsTheStiffestQuarterPeriodOfTheSmallestPair) {
  const double m_min = mass_of(0.001), m_eff = 0.5 * m_min;
  ContactLaw unloading;  // K2 = 800 / 0.5^2 = 3200 > 3.5 kt = K1 = 800: the K2 branch
  unloading.restitution = 0.5;
  const double dt_unloading = 0.5 * M_PI * std::sqrt(m_eff / 3200.0) / 10.0;
  EXPECT_NEAR(automatic_step(unloading, {0.002, 0.001, 0.0015}, 10.0) / dt_unloading, 1.0, 1e-14);
  ContactLaw tangential;  // kt = 2 K1: 3.5 kt = 5600 > K2 = 3200: the tangential-rotational branch
  tangential.restitution = 0.5;
  tangential.tangential_stiffness_ratio = 2.0;
  const double dt_tangential = 0.5 * M_PI / std::sqrt(3.5 * 2.0 * 800.0 / m_eff) / 25.0;
  EXPECT_NEAR(automatic_step(tangential, {0.002, 0.001, 0.0015}, 25.0) / dt_tangential, 1.0, 1e-14);
  // one small sphere among large ones: still m_min / 2 (the rule is the smallest possible pair)
  EXPECT_NEAR(automatic_step(unloading, {0.002, 0.002, 0.001}, 10.0) / dt_unloading, 1.0, 1e-14);
  // the default law: e = 0.25 (K2 = 16 K1) wins over kt = 2/7 K1 (3.5 kt = K1)
  const double dt_default = 0.5 * M_PI * std::sqrt(0.5 * mass_of(0.002) / 12800.0) / 10.0;
  EXPECT_NEAR(automatic_step(ContactLaw{}, {0.002}, 10.0) / dt_default, 1.0, 1e-14);
}

// ---- the tangential spring: rotation into the contact plane, zeta_t ----

// The kernel's tangential spring: the stored s is rotated into the current tangent plane keeping
// |s| (header: "spring s rotated into the current tangent plane keeping |s|"), then s += v_t dt,
// F_t = -kt s - 2 zeta_t sqrt(m_eff kt) v_t below the Coulomb limit. Normal n0 = x turned by
// alpha about z: a spring along y (in the plane of the turn) turns with it by alpha, one along z
// (the turn's axis) stays; any spring keeps its length and ends normal to n1. By hand, to 1e-14 (a few roundings).
TEST(ContactClaims, TangentialSpringIsRotatedIntoTheNewContactPlaneAndDampedByZetaT) {
  const double k1 = 800, kt = 2.0 / 7.0 * k1, zeta_t = 0.3, m_eff = 2.5e-5, dt = 1e-6, mu = 0.5;
  law::LawLanes p{};
  p.normal.k_load = k1, p.normal.k_unload = k1 / 0.0625, p.normal.plastic_fraction = 1 - 0.0625;
  p.tangential.k_tangential = kt, p.tangential.inv_k_tangential = 1 / kt;
  p.tangential.damping_tangential = 2 * zeta_t * std::sqrt(kt);
  p.tangential.friction = mu;
  const double alpha = 0.3, s0 = 1e-7, overlap = 1e-5;  // F_n = 8 mN: mu F_n = 4 mN >> kt s0 = 23 uN
  law::ContactKinematics<double> k{};
  k.overlap = overlap;
  k.nx = std::cos(alpha), k.ny = std::sin(alpha), k.nz = 0;
  k.sqrt_m_eff = std::sqrt(m_eff);
  auto tol = [](double scale) { return 1e-14 * scale + 1e-30; };
  {  // in the plane of the turn: rotated by alpha
    law::ContactHistory<double> h{overlap, 0, s0, 0};
    const law::ContactForce<double> f = law::walton_braun_contact(p, k, h, dt);
    EXPECT_NEAR(h.sx, -s0 * std::sin(alpha), tol(s0));
    EXPECT_NEAR(h.sy, s0 * std::cos(alpha), tol(s0));
    EXPECT_NEAR(h.sz, 0.0, tol(s0));
    EXPECT_NEAR(f.tx, kt * s0 * std::sin(alpha), tol(kt * s0));
    EXPECT_NEAR(f.ty, -kt * s0 * std::cos(alpha), tol(kt * s0));
    EXPECT_NEAR(f.normal, k1 * overlap, tol(k1 * overlap));
  }
  {  // along the turn's axis: unchanged
    law::ContactHistory<double> h{overlap, 0, 0, s0};
    law::walton_braun_contact(p, k, h, dt);
    EXPECT_NEAR(h.sx, 0.0, tol(s0));
    EXPECT_NEAR(h.sy, 0.0, tol(s0));
    EXPECT_NEAR(h.sz, s0, tol(s0));
  }
  {  // any spring: tangent to n1, its length kept
    law::ContactHistory<double> h{overlap, 0, 0.6 * s0, 0.8 * s0};
    law::walton_braun_contact(p, k, h, dt);
    EXPECT_NEAR(h.sx * k.nx + h.sy * k.ny + h.sz * k.nz, 0.0, tol(s0));
    EXPECT_NEAR(std::hypot(h.sx, h.sy, h.sz), s0, tol(s0));
  }
  {  // zeta_t: a fresh spring and a tangential slip velocity u along z (normal n1)
    const double u = 0.01;
    k.vx = 0, k.vy = 0, k.vz = u;
    law::ContactHistory<double> h{overlap, 0, 0, 0};
    const law::ContactForce<double> f = law::walton_braun_contact(p, k, h, dt);
    const double expected = -kt * u * dt - 2 * zeta_t * std::sqrt(m_eff * kt) * u;  // -3.7 uN - 14.3 uN
    EXPECT_NEAR(f.tz, expected, tol(std::abs(expected)));
    EXPECT_NEAR(h.sz, u * dt, tol(u * dt));
    // past the Coulomb limit (u 100x): |F_t| = mu F_n and the spring is -F_t / kt
    k.vz = 100 * u;
    law::ContactHistory<double> g{overlap, 0, 0, 0};
    const law::ContactForce<double> fs = law::walton_braun_contact(p, k, g, dt);
    EXPECT_NEAR(fs.tz, -mu * k1 * overlap, tol(mu * k1 * overlap));
    EXPECT_NEAR(g.sz, mu * k1 * overlap / kt, tol(mu * k1 * overlap / kt));
  }
}

// The tangential-rotational mode of a sphere resting on a plane (stuck, mu = 100): the contact
// point's slip s obeys s'' (m / c) + kt s + gamma_t s' = 0 with c = 1 + m r_c^2 / I = 1 + 2.5
// (r_c / r)^2 (= 3.5 to 2e-4), so omega_t = sqrt(c kt / m) (README's sqrt(3.5 kt / m_eff), m_eff
// = m for a wall) and zeta_eff = zeta_t sqrt(c). Kicked to a slip speed u0: u(t) = u0 exp(-zeta_eff
// omega_t t) (cos w_d t - zeta_eff / sqrt(1 - zeta_eff^2) sin w_d t). At 400 steps per tangential
// quarter-period (omega_t h = pi/800) the dashpot's half-step lag is an error of order zeta_eff
// omega_t h = 2e-4 of u0 per unit of omega_t t, and the trace is compared over one period
// (omega_t t <= 2 pi): within 2 pi zeta_eff omega_t h + (omega_t h)^2 of u0 = 0.13 % (0.3 % of the
// peak-to-peak decay it checks, so a zeta_t wrong by 1 % fails).
TEST(ContactClaims, TangentialRotationalModeOfARestingSphereRingsAtItsClosedFormWithZetaT) {
  const double zeta_t = 0.1, kt = 2.0 / 7.0 * kLoad, m = pellet_mass();
  const double static_overlap = m * kG / kLoad, rc = kRadius - 0.5 * static_overlap;
  const double c = 1 + 2.5 * (rc / kRadius) * (rc / kRadius);
  const double omega_t = std::sqrt(c * kt / m), zeta = zeta_t * std::sqrt(c);
  const double h = 0.5 * M_PI / omega_t / 400.0;
  WorldConfig cfg;
  cfg.time_step = h;
  cfg.domain_min = {-0.05, -0.05, -0.05};
  cfg.domain_max = {0.05, 0.05, 0.05};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.friction = 100.0;
  mat.contact.normal_damping_ratio = 0.5;
  mat.contact.tangential_damping_ratio = zeta_t;
  const MaterialId mid = must(w.add_material(mat));
  must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, mid}));
  const double u0 = 1e-3;
  const ParticleId p = must(w.add_sphere({{0, 0, kRadius - static_overlap}, kRadius, {u0, 0, 0}, {}, mid}));
  const double wd = omega_t * std::sqrt(1 - zeta * zeta);
  const double t_end = 2 * M_PI / omega_t;
  double worst = 0, u_min = 0;
  while (w.time() < t_end) {
    must(w.advance_steps(1).status);
    const ParticleView v = w.particles();
    const auto i = static_cast<std::size_t>(w.index_of(p));
    const double u = v.vel_x[i] - rc * v.omega_y[i];  // contact point, x: v + w x (-r_c z)
    const double t = w.time();
    const double expected =
        u0 * std::exp(-zeta * omega_t * t) * (std::cos(wd * t) - zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    worst = std::max(worst, std::abs(u - expected));
    u_min = std::min(u_min, u);
  }
  const double wh = omega_t * h, tol = 2 * M_PI * zeta * wh + wh * wh;
  std::printf(
      "[t-mode] omega_t = %.1f rad/s (sqrt(3.5 kt/m) = %.1f), zeta_eff %.4f: worst |u - closed| = %.2e u0 "
      "(tol %.1e), first trough %.4f u0\n",
      omega_t, std::sqrt(3.5 * kt / m), zeta, worst / u0, tol, u_min / u0);
  EXPECT_LT(worst, tol * u0);
}

// ---- a translating wall's velocity enters the contact ----

// A sphere at rest on a plane that moves sideways at V (plane's velocity, the plane itself staying
// the same set): the plane's surface slips under it, friction mu m g drags it (a = mu g, the spin
// falls at 5 mu g / (2 r_c) ... ) until it rolls; then, by the angular momentum about the contact
// point in the plane's frame (friction acts there, normal force and gravity through the centre's
// vertical), m v' r_c + I w = const, so v = V (1 - 1 / (1 + I / (m r_c^2))) = 2/7 V (r_c = r - delta/2
// exactly). During the slip F_t = mu F_n exactly and F_n = m g (resting at the static overlap):
// the acceleration mu g to 1e-9; the rolling speed to 1e-6 (the spring transient damped by zeta_t).
TEST(ContactClaims, PlaneMovingSidewaysDragsARestingSphereByFrictionToTwoSeventhsOfItsSpeed) {
  const double V = 0.2, mu = 0.3, m = pellet_mass();
  WorldConfig cfg;
  cfg.domain_min = {-0.5, -0.1, -0.05};
  cfg.domain_max = {0.5, 0.1, 0.05};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.friction = mu;
  mat.contact.normal_damping_ratio = 0.5;
  mat.contact.tangential_damping_ratio = 0.5;
  const MaterialId mid = must(w.add_material(mat));
  must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {V, 0, 0}, mid}));
  const double static_overlap = m * kG / kLoad, rc = kRadius - 0.5 * static_overlap;
  const ParticleId p = must(w.add_sphere({{0, 0, kRadius - static_overlap}, kRadius, {}, {}, mid}));
  auto vx = [&]() { return w.particles().vel_x[static_cast<std::size_t>(w.index_of(p))]; };
  must(w.advance_steps(200).status);  // past the spring's first steps (kt s < mu F_n)
  const double v1 = vx(), t1 = w.time();
  must(w.advance_steps(1000).status);  // 5 ms of the ~20 ms slip (V / (3.5 mu g))
  const double a = (vx() - v1) / (w.time() - t1);
  const double inertia = 0.4 * m * kRadius * kRadius;
  const double v_roll = V * (1 - 1 / (1 + inertia / (m * rc * rc)));
  must(w.advance(0.2).status);
  std::printf("[moving plane] slip acceleration %.9f (mu g %.9f), rolling speed %.9f (2/7 V at r_c: %.9f)\n", a,
              mu * kG, vx(), v_roll);
  EXPECT_NEAR(a / (mu * kG), 1.0, 1e-9);
  EXPECT_NEAR(vx() / v_roll, 1.0, 1e-6);
}

// ---- the hatched plate: orientation and the angle under a speed change ----

struct Probe {
  std::uint32_t feature;
  Vec3 normal;
};

constexpr double kStud = 0.003, kGroove = 0.002, kDepth = 0.0015, kPitch = kStud + kGroove, kPlateR = 0.15;

/// Feature of stud (i, j) by the documented numbering (hatched_plate.hpp): 1 + (i + N)(2N + 1) +
/// (j + N), N = floor(R / pitch) + 1.
std::uint32_t stud_feature(int i, int j) {
  const int n = static_cast<int>(std::floor(kPlateR / kPitch)) + 1;
  return static_cast<std::uint32_t>(1 + (i + n) * (2 * n + 1) + (j + n));
}

/// Places a PS- sphere (r = 0.8 mm) in the groove against the +u side of stud (i, j), in the
/// plate frame turned by theta, advances one step and returns its one plate contact.
Probe probe_stud_side(World& w, WallId plate, MaterialId m, double theta, int i, int j) {
  const double r = 0.0008;
  const double u = i * kPitch + 0.5 * kStud + r - 1e-6, v = j * kPitch, z = 0.9e-3;
  const Vec3 at{u * std::cos(theta) - v * std::sin(theta), u * std::sin(theta) + v * std::cos(theta), z};
  const ParticleId id = must(w.add_sphere({at, r, {}, {}, m}));
  must(w.advance_steps(1).status);
  Probe out{~0u, {}};
  int found = 0;
  for (const auto& c : w.contacts())
    if (c.kind == ContactKind::particle_wall && c.wall == plate && c.a == id) out = {c.feature, c.normal}, ++found;
  EXPECT_EQ(found, 1);
  return out;
}

World plate_world(double orientation, double omega, WallId& plate, MaterialId& m) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.time_step = 1e-5;               // 3.5 steps per tangential quarter-period of the 0.8 mm probe: a probe
  cfg.allow_coarse_time_step = true;  // needs no accuracy, it stays one step
  cfg.domain_min = {-0.2, -0.2, -0.05};
  cfg.domain_max = {0.2, 0.2, 0.2};
  World w = must(World::create(cfg));
  m = must(w.add_material({}));
  HatchedPlateDef d;
  d.orientation = orientation;
  d.angular_velocity = omega;
  d.material = m;
  plate = must(w.add_hatched_plate(d));
  return w;
}

// walls.hpp: "grid along x and y with a stud on the axis", `orientation` the grid angle at t = 0.
// A sphere against the side of stud (i, j) finds that stud (feature by the documented numbering)
// with the normal -(cos theta, sin theta, 0) to rounding; one on the axis at the stud-top height
// rests on the central stud (0, 0).
TEST(ContactClaims, HatchedPlateHasAStudOnTheAxisAndItsGridAtTheGivenOrientation) {
  for (double orientation : {0.0, 0.4}) {
    WallId plate;
    MaterialId m;
    World w = plate_world(orientation, 0.0, plate, m);
    for (const auto& [i, j] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{-3, 7}, std::pair{20, -11}}) {
      const Probe pr = probe_stud_side(w, plate, m, orientation, i, j);
      EXPECT_EQ(pr.feature, stud_feature(i, j)) << orientation << " " << i << "," << j;
      EXPECT_NEAR(pr.normal.x, -std::cos(orientation), 1e-12);
      EXPECT_NEAR(pr.normal.y, -std::sin(orientation), 1e-12);
      EXPECT_NEAR(pr.normal.z, 0.0, 1e-12);
    }
    const ParticleId top = must(w.add_sphere({{0, 0, kDepth + kRadius - 1e-6}, kRadius, {}, {}, m}));
    must(w.advance_steps(1).status);
    int on_central = 0;
    for (const auto& c : w.contacts())
      if (c.a == top) on_central += c.feature == stud_feature(0, 0) && std::abs(c.normal.z + 1) < 1e-12;
    EXPECT_EQ(on_central, 1) << orientation;
  }
}

// set_wall_angular_velocity mid-run: "the plate's angle stays continuous". 0.2 s at 20 rad/s, then
// 0.1 s at -35 rad/s: the grid's angle is 20 * 0.2 - 35 * 0.1 (+ the probe's step) = 0.5 rad, not
// the -7 rad that omega_2 t would give; probed at a stud 60 mm out (a jump of 1e-9 rad moves it
// 6e-11 m): the normal to 1e-12 and the stud.
TEST(ContactClaims, HatchedPlateAngleStaysContinuousWhenItsSpeedChanges) {
  WallId plate;
  MaterialId m;
  World w = plate_world(0.0, 20.0, plate, m);
  must(w.advance_steps(20000).status);
  const double t1 = w.time();
  must(w.set_wall_angular_velocity(plate, -35.0));
  must(w.advance_steps(10000).status);
  // the probe's contact is found after its step, at time() + dt
  const double theta = 20.0 * t1 - 35.0 * (w.time() + 1e-5 - t1);
  const Probe pr = probe_stud_side(w, plate, m, theta, 12, 0);
  std::printf("[plate angle] theta = %.6f rad: normal (%.12f, %.12f)\n", theta, pr.normal.x, pr.normal.y);
  EXPECT_EQ(pr.feature, stud_feature(12, 0));
  EXPECT_NEAR(pr.normal.x, -std::cos(theta), 1e-12);
  EXPECT_NEAR(pr.normal.y, -std::sin(theta), 1e-12);
}

}  // namespace
}  // namespace dem::test
