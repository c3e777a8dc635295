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

// e = sqrt(K1/K2) within 0.5 %, as the maximum error over 20 contact-entry phases, at 10 steps per
// unloading quarter-period, zeta = 0; and the duration within 1 %.
TEST(NormalImpact, RestitutionAndDurationMatchEq4OnEveryTarget) {
  for (Target t : kTargets)
    for (double e : kRestitutions) {
      double worst_e = 0, worst_t = 0;
      for (int k = 0; k < kPhases; ++k) {
        ImpactSpec s;
        s.target = t;
        s.restitution = e;
        s.steps_per_unloading_quarter = 10.0;
        s.phase = (k + 0.5) / kPhases;
        const ImpactResult r = normal_impact(s);
        ASSERT_TRUE(r.ended);
        worst_e = std::max(worst_e, std::abs(r.restitution / e - 1.0));
        worst_t = std::max(worst_t, std::abs(r.duration / r.expected_duration - 1.0));
      }
      std::printf("[impact] %-13s e=%.2f  max |e_sim/e-1| = %.3e  max |t/t_exact-1| = %.3e\n", name_of(t), e, worst_e,
                  worst_t);
      EXPECT_LT(worst_e, 0.005) << name_of(t) << " e=" << e;
      EXPECT_LT(worst_t, 0.01) << name_of(t) << " e=" << e;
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
// quarter-period for a pellet pair at e = 0.25); reported, bounded loosely.
TEST(NormalImpact, ErrorAtLiggghtsTimeStepIsReported) {
  for (Target t : {Target::pair, Target::plane}) {
    double worst_e = 0, worst_t = 0, mean_e = 0;
    for (int k = 0; k < kPhases; ++k) {
      ImpactSpec s;
      s.target = t;
      s.time_step = 1.856e-5;
      s.phase = (k + 0.5) / kPhases;
      const ImpactResult r = normal_impact(s);
      worst_e = std::max(worst_e, std::abs(r.restitution / 0.25 - 1.0));
      worst_t = std::max(worst_t, std::abs(r.duration / r.expected_duration - 1.0));
      mean_e += r.restitution / kPhases;
    }
    std::printf("[impact@liggghts-dt] %-6s mean e = %.4f  max |e_sim/e-1| = %.3e  max |t/t_exact-1| = %.3e\n",
                name_of(t), mean_e, worst_e, worst_t);
    EXPECT_LT(worst_e, 0.5);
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

}  // namespace
}  // namespace dem::test
