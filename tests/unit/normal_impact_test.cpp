// Normal impacts against the seed's eq. 3-4: restitution, force-overlap trace, contact duration.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

constexpr Target kTargets[] = {Target::pair, Target::plane, Target::cylinder, Target::lid, Target::rotating_disk};
constexpr double kRestitutions[] = {0.1, 0.25, 0.5, 0.9};
constexpr int kPhases = 20;

// Velocity Verlet's error on eq. 3 at a time step h, for omega_i = sqrt(K_i / m_eff):
// - Within a branch the force is linear and velocity Verlet is exact up to its frequency: it
//   follows a harmonic orbit of frequency omega~ = (2/h) asin(omega h / 2) (the scheme's
//   invariant), so each branch's quarter-period is pi/2 / omega~ (shorter by (omega h)^2/24).
// - Where the force has a kink inside a step (entry on K1, release on K2, at a fraction phi of the
//   step) the half-kicks apply K v h (1 - phi) h / 2 for an exact impulse K v (1 - phi)^2 h^2 / 2:
//   a velocity error K h^2 phi (1 - phi) / (2 m_eff) <= (omega h)^2 / 8 of the speed there. At
//   entry that is (omega_1 h)^2 / 8 = e^2 (omega_2 h)^2 / 8, at release (omega_2 h)^2 / 8, so
//   |e_sim / e - 1| <= (1 + e^2) (omega_2 h)^2 / 8: 0.31-0.34 % at 10 steps per K2 quarter-period.
// - The duration's kinks leave a remainder of third order: a model integration of eq. 3 over 400
//   entry phases (e 0.1-0.9, 3.75-10 steps per quarter) gives at most 0.005 (omega_2 h)^3 of the
//   duration; bounded here by (omega_2 h)^3 / 40 (0.01 % at 10 steps per quarter).
struct VerletBounds {
  double restitution;         // bound on |e_sim / e - 1|
  double duration;            // the duration velocity Verlet gives [s]
  double duration_tolerance;  // relative
};
VerletBounds verlet_bounds(const ImpactResult& r, double e) {
  const double h = r.time_step, w1 = std::sqrt(r.k_load / r.m_eff), w2 = std::sqrt(r.k_unload / r.m_eff);
  auto quarter = [h](double w) { return 0.5 * M_PI / ((2.0 / h) * std::asin(0.5 * w * h)); };
  return {(1.0 + e * e) * (w2 * h) * (w2 * h) / 8.0, quarter(w1) + quarter(w2), std::pow(w2 * h, 3) / 40.0};
}

// e = sqrt(K1/K2) as the maximum error over 20 contact-entry phases at 10 steps per unloading
// quarter-period, zeta = 0, within velocity Verlet's kink bound (1 + e^2)(omega_2 h)^2 / 8 (above),
// and the duration: the closed form pi/2 sqrt(m_eff/K1) + pi/2 sqrt(m_eff/K2) with velocity
// Verlet's frequencies, within (omega_2 h)^3 / 40; the closed form itself within (omega_2 h)^2/24.
TEST(NormalImpact, RestitutionAndDurationMatchEq4OnEveryTarget) {
  for (Target t : kTargets)
    for (double e : kRestitutions) {
      double worst_e = 0, worst_t = 0, worst_closed = 0;
      VerletBounds b{};
      for (int k = 0; k < kPhases; ++k) {
        ImpactSpec s;
        s.target = t;
        s.restitution = e;
        s.steps_per_unloading_quarter = 10.0;
        s.phase = (k + 0.5) / kPhases;
        const ImpactResult r = normal_impact(s);
        ASSERT_TRUE(r.ended);
        b = verlet_bounds(r, e);
        // the closed form, from the spec alone (not the harness's expected_duration)
        const double closed = 0.5 * M_PI * (std::sqrt(r.m_eff / kLoad) + std::sqrt(r.m_eff * e * e / kLoad));
        worst_e = std::max(worst_e, std::abs(r.restitution / e - 1.0));
        worst_t = std::max(worst_t, std::abs(r.duration / b.duration - 1.0));
        worst_closed = std::max(worst_closed, std::abs(r.duration / closed - 1.0));
      }
      std::printf(
          "[impact] %-13s e=%.2f  max |e_sim/e-1| = %.3e (bound %.3e)  max |t/t_verlet-1| = %.3e (bound %.1e), "
          "|t/t_exact-1| = %.3e\n",
          name_of(t), e, worst_e, b.restitution, worst_t, b.duration_tolerance, worst_closed);
      EXPECT_LT(worst_e, b.restitution) << name_of(t) << " e=" << e;
      EXPECT_LT(worst_t, b.duration_tolerance) << name_of(t) << " e=" << e;
      const double w2h = 0.5 * M_PI / 10.0;  // omega_2 h at 10 steps per quarter
      EXPECT_LT(worst_closed, w2h * w2h / 24.0 + b.duration_tolerance) << name_of(t) << " e=" << e;
    }
}

// The force-overlap trace follows eq. 3: slope K1 on loading, K2 on unloading, zero at delta_0.
TEST(NormalImpact, TraceFollowsLoadingAndUnloadingLines) {
  for (Target t : kTargets) {
    ImpactSpec s;
    s.target = t;
    s.restitution = 0.25;
    s.phase = 0.37;
    const ImpactResult r = normal_impact(s);
    int loading = 0, unloading = 0, zero = 0;
    for (const TracePoint& p : r.trace) {
      const double delta_0 = p.overlap_max * (1.0 - r.k_load / r.k_unload);
      const double scale = r.k_load * p.overlap_max;
      if (p.overlap >= p.overlap_max) {
        EXPECT_NEAR(p.normal_force, r.k_load * p.overlap, 1e-12 * scale);
        ++loading;
      } else if (p.overlap > delta_0) {
        EXPECT_NEAR(p.normal_force, r.k_unload * (p.overlap - delta_0), 1e-12 * scale);
        ++unloading;
      } else {
        EXPECT_EQ(p.normal_force, 0.0);
        ++zero;
      }
    }
    EXPECT_GE(loading, 20) << name_of(t);
    EXPECT_GE(unloading, 5) << name_of(t);
    EXPECT_GE(zero, 1) << name_of(t);  // the residual overlap is crossed with the contact alive
  }
}

// Error of the model at the peer's time step (LIGGGHTS dt = 1.856e-5 s: 3.75 steps per unloading
// quarter-period for a pellet pair at e = 0.25, 5.3 against a wall): within the same velocity
// Verlet bounds as above (restitution 2.3 % pair, 1.2 % wall; duration 0.18 %, 0.07 %).
TEST(NormalImpact, ErrorAtLiggghtsTimeStepIsWithinVelocityVerletsBounds) {
  for (Target t : {Target::pair, Target::plane}) {
    double worst_e = 0, worst_t = 0, mean_e = 0;
    VerletBounds b{};
    for (int k = 0; k < kPhases; ++k) {
      ImpactSpec s;
      s.target = t;
      s.time_step = 1.856e-5;
      s.phase = (k + 0.5) / kPhases;
      const ImpactResult r = normal_impact(s);
      ASSERT_TRUE(r.ended);
      b = verlet_bounds(r, 0.25);
      worst_e = std::max(worst_e, std::abs(r.restitution / 0.25 - 1.0));
      worst_t = std::max(worst_t, std::abs(r.duration / b.duration - 1.0));
      mean_e += r.restitution / kPhases;
    }
    std::printf(
        "[impact@liggghts-dt] %-6s mean e = %.4f  max |e_sim/e-1| = %.3e (bound %.3e)  max |t/t_verlet-1| = "
        "%.3e (bound %.1e)\n",
        name_of(t), mean_e, worst_e, b.restitution, worst_t, b.duration_tolerance);
    EXPECT_LT(worst_e, b.restitution) << name_of(t);
    EXPECT_LT(worst_t, b.duration_tolerance) << name_of(t);
  }
}

// zeta > 0: restitution below sqrt(K1/K2) and the normal force never pulls.
TEST(NormalImpact, ViscousTermLowersRestitutionAndNeverPulls) {
  for (Target t : {Target::pair, Target::plane}) {
    for (double zeta : {0.05, 0.2}) {
      ImpactSpec s;
      s.target = t;
      s.restitution = 0.5;
      s.normal_damping = zeta;
      s.phase = 0.5;
      const ImpactResult r = normal_impact(s);
      EXPECT_LT(r.restitution, 0.5 * (1.0 - 1e-3)) << name_of(t) << " zeta=" << zeta;
      EXPECT_GT(r.restitution, 0.0);
      for (const TracePoint& p : r.trace) EXPECT_GE(p.normal_force, 0.0);
      // while separating fast the dashpot would pull if unclipped: the clip must be active somewhere
      bool clipped = false;
      for (const TracePoint& p : r.trace) clipped |= (p.overlap > 0 && p.normal_force == 0.0);
      EXPECT_TRUE(clipped);
    }
  }
}

// The model's own ODE, integrated finely (RK4, 20,000 steps per loading quarter-period): overlap d,
// approach speed v, m_eff d'' = -F, F = max(0, F_ep + 2 zeta sqrt(m_eff K) v), K = K1 on the
// loading line (d at its maximum) and K2 off it. Returns the separation / approach speed.
double damped_restitution_reference(double k1, double e, double zeta, double m_eff, double v0) {
  const double k2 = k1 / (e * e);
  double d = 0, v = v0, d_max = 0;
  const double h = 0.5 * M_PI * std::sqrt(m_eff / k1) / 20000.0;
  auto accel = [&](double dd, double vv, double dm) {
    const double dmax = std::max(dm, dd);
    const bool loading = dd >= dmax;
    const double fep = std::max(0.0, std::min(k1 * dd, k2 * (dd - dmax * (1 - k1 / k2))));
    const double c = 2 * zeta * std::sqrt(m_eff * (loading ? k1 : k2));
    return fep > 0 ? -std::max(0.0, fep + c * vv) / m_eff : 0.0;
  };
  for (int i = 0; i < 100000000; ++i) {
    const double a1 = accel(d, v, d_max);
    const double a2 = accel(d + 0.5 * h * v, v + 0.5 * h * a1, d_max);
    const double a3 = accel(d + 0.5 * h * (v + 0.5 * h * a1), v + 0.5 * h * a2, d_max);
    const double a4 = accel(d + h * (v + 0.5 * h * a2), v + h * a3, d_max);
    d += h * (v + h * (a1 + a2 + a3) / 6.0);
    v += h * (a1 + 2 * a2 + 2 * a3 + a4) / 6.0;
    d_max = std::max(d_max, d);
    if (v < 0 && accel(d, v, d_max) == 0.0) return -v / v0;  // released: the speed stays
  }
  return NAN;
}

// zeta > 0 against the model's ODE: the engine (10 steps per unloading quarter-period, mean over
// 8 entry phases) within 1.5 % (the dashpot's velocity is the half-step one: an O(zeta omega dt) error,
// 1.2 % at zeta 0.3, e 0.9). Before the loading line was told by the overlap being at its
// maximum (it was told by comparing K1 d with K2 (d - d0), equal there up to rounding), the
// damping's K flipped between K1 and K2 on the loading line and missed this by up to 20 %.
TEST(NormalImpact, DampedRestitutionFollowsTheModelOde) {
  for (Target t : {Target::pair, Target::plane})
    for (double e : {0.25, 0.5, 0.9})
      for (double zeta : {0.05, 0.1, 0.3}) {
        double mean = 0, k1 = 0, m_eff = 0;
        for (int phase = 0; phase < 8; ++phase) {
          ImpactSpec s;
          s.target = t;
          s.restitution = e;
          s.normal_damping = zeta;
          s.phase = (phase + 0.5) / 8;
          const ImpactResult r = normal_impact(s);
          mean += r.restitution / 8;
          k1 = r.k_load, m_eff = r.m_eff;
        }
        const double ref = damped_restitution_reference(k1, e, zeta, m_eff, 1.0);
        std::printf("[damped] %-6s e %.2f zeta %.2f: engine %.5f, ODE %.5f (%+.3f %%)\n", name_of(t), e, zeta, mean,
                    ref, 100 * (mean / ref - 1));
        EXPECT_NEAR(mean / ref, 1.0, 0.015) << name_of(t) << " e " << e << " zeta " << zeta;
      }
}

// zeta > 0 in closed form. Loading (K1, from delta = 0 at speed v0): a damped oscillator stops at
// omega_d t = acos(zeta), delta_max = (v0 / omega_1) exp(-phi), phi = zeta acos(zeta) / sqrt(1 - zeta^2).
// Unloading (K2 about delta_0, from y0 = delta_max - delta_0 = e^2 delta_max at rest): the total
// K2 y + c2 y' reaches 0 (the clip, then free flight) at omega_d t = acos(zeta), with speed
// y0 omega_2 exp(-phi). So e_damped = e exp(-2 zeta acos(zeta) / sqrt(1 - zeta^2)) (0.744 e at
// zeta 0.1). Tolerance, at 200 steps per K2 quarter-period (omega_2 h = pi/400) and the mean over
// 8 entry phases: the dashpot's first-order errors, each bounded by its absolute size, the jump
// of c1 v0 at entry (averaging out over the phases) and the half-step velocity's lag of h/2
// (c (h/2) |dv| per branch: zeta omega_1 h on loading, zeta omega_2 h on unloading, relative), plus
// the kinks' (1 + e^2)(omega_2 h)^2 / 8: zeta (omega_1 + omega_2) h + (1 + e^2)(omega_2 h)^2 / 8.
TEST(NormalImpact, DampedRestitutionMatchesTheClosedForm) {
  for (Target t : {Target::pair, Target::plane})
    for (double e : {0.25, 0.5, 0.9})
      for (double zeta : {0.05, 0.1, 0.3}) {
        double mean = 0, tol = 0;
        for (int phase = 0; phase < 8; ++phase) {
          ImpactSpec s;
          s.target = t;
          s.restitution = e;
          s.normal_damping = zeta;
          s.steps_per_unloading_quarter = 200.0;
          s.phase = (phase + 0.5) / 8;
          const ImpactResult r = normal_impact(s);
          ASSERT_TRUE(r.ended);
          mean += r.restitution / 8;
          const double h = r.time_step, w1h = std::sqrt(r.k_load / r.m_eff) * h,
                       w2h = std::sqrt(r.k_unload / r.m_eff) * h;
          tol = zeta * (w1h + w2h) + (1 + e * e) * w2h * w2h / 8.0;
        }
        const double closed = e * std::exp(-2.0 * zeta * std::acos(zeta) / std::sqrt(1.0 - zeta * zeta));
        std::printf("[damped-closed] %-6s e %.2f zeta %.2f: engine %.6f, closed form %.6f (%+.2e, tol %.1e)\n",
                    name_of(t), e, zeta, mean, closed, mean / closed - 1, tol);
        EXPECT_NEAR(mean / closed, 1.0, tol) << name_of(t) << " e " << e << " zeta " << zeta;
      }
}

}  // namespace
}  // namespace dem::test
