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

}  // namespace
}  // namespace dem::test
