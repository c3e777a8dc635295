// Calibration from compression records: recovery of K1, K2 and e from model curves with a toe and
// noise, Table 1 from pellets drawn from it, the simulated test against the fit, the impact
// restitution with damping, and the named errors for bad records.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "calibrate.hpp"
#include "compression_curve.hpp"
#include "compression_fit.hpp"
#include "compression_sim.hpp"
#include "synthetic_curve.hpp"

namespace calibration {
namespace {

std::string temp(const std::string& name) { return testing::TempDir() + "/" + name; }

PelletFit must_fit(const SyntheticPellet& p, bool ta = false) {
  CompressionCurve c = make_curve(p);
  const std::string path = temp(ta ? "pellet.txt" : "pellet.csv");
  EXPECT_TRUE(ta ? write_ta_export(c, path) : write_csv(c, path));
  auto read = read_compression_curve(path);
  EXPECT_TRUE(read.ok()) << read.status().message;
  auto f = fit_pellet(*read);
  EXPECT_TRUE(f.ok()) << f.status().message;
  return *f;
}

// Noise: force 0.5 mN (0.36 % of the 0.14 N cycle peak), displacement 0.05 um; toe 20 um after a
// 20 um approach. Variants: a dwell with 10 % relaxation, an unloading record stopping at 5 % of
// the peak, two cycles, the analyser export in grams-force.
TEST(CompressionFit, RecoversK1K2AndRestitutionWithin2PercentThroughToeAndNoise) {
  struct Variant {
    const char* name;
    double k1, e, dwell, stop;
    int cycles;
    bool ta;
  } variants[] = {{"plain", 870, 0.31, 0, 0, 1, false},
                  {"soft", 400, 0.25, 0, 0, 1, false},
                  {"stiff", 1600, 0.45, 0, 0, 1, true},
                  {"dwell", 870, 0.31, 2.0, 0, 1, false},
                  {"unload stops at 5 %", 870, 0.31, 0, 0.05, 1, true},
                  {"two cycles", 870, 0.31, 0, 0, 2, true}};
  for (const Variant& v : variants) {
    SyntheticPellet p;
    p.k_load = v.k1;
    p.k_unload = v.k1 / (v.e * v.e);
    p.toe = 20e-6;
    p.dwell_s = v.dwell;
    p.dwell_relaxation = v.dwell > 0 ? 0.1 : 0.0;
    p.unload_stop = v.stop;
    p.cycles = v.cycles;
    p.seed = 7;
    const PelletFit f = must_fit(p, v.ta);
    EXPECT_NEAR(f.k_load / p.k_load, 1.0, 0.02) << v.name;
    EXPECT_NEAR(f.k_unload / p.k_unload, 1.0, 0.02) << v.name;
    EXPECT_NEAR(f.restitution_stiffness / v.e, 1.0, 0.02) << v.name;
    EXPECT_NEAR(f.toe, p.gap + p.toe, 1e-6) << v.name;  // the toe: where the linear loading meets F = 0
    EXPECT_EQ(f.cycles.size(), static_cast<std::size_t>(v.cycles + 1)) << v.name;  // + the last loading to breakage
    EXPECT_TRUE(f.broken) << v.name;
    EXPECT_NEAR(f.breakage_force, p.breakage_force, 2e-3) << v.name;
    if (v.dwell == 0) {  // delta_0 = delta_max (1 - K1/K2) of eq. 3, and the energy ratio = e^2
      EXPECT_NEAR(f.residual / f.residual_model, 1.0, 0.02) << v.name;
      EXPECT_NEAR(f.restitution_energy / v.e, 1.0, 0.03) << v.name;
    } else {  // the relaxation at constant displacement dissipates: the energy e lies below
      EXPECT_LT(f.restitution_energy, 0.97 * v.e) << v.name;
      EXPECT_NEAR(f.dwell_relaxation, 0.1 * 0.14, 2e-3) << v.name;
    }
    std::printf("%-20s K1 %+.3f %%, K2 %+.3f %%, e %+.3f %% (energy e %.4f), toe error %.2f um\n", v.name,
                100 * (f.k_load / p.k_load - 1), 100 * (f.k_unload / p.k_unload - 1),
                100 * (f.restitution_stiffness / v.e - 1), f.restitution_energy, 1e6 * (f.toe - p.gap - p.toe));
  }
}

// 150 pellets drawn from Table 1 (force and diameter together through the strength): the reported
// mean and std reproduce Table 1 within three standard errors of a sample of 150 (the standard
// error of a standard deviation from the sample's own kurtosis: the log-normal strength has a tail).
TEST(CompressionFit, SyntheticPelletsReproduceTable1WithinTheSamplingError) {
  const int n = 150;
  std::mt19937_64 rng(2024);
  std::vector<double> k1, e, fb, sigma;
  for (int k = 0; k < n; ++k) {
    double strength = 0;
    const SyntheticPellet p = draw_table1_pellet(rng, k, strength);
    const PelletFit f = must_fit(p, k % 2 == 1);
    k1.push_back(1e-3 * f.k_load);
    e.push_back(f.restitution_stiffness);
    fb.push_back(f.breakage_force);
    sigma.push_back(1e-6 * f.strength);
  }
  auto check = [&](const char* name, const std::vector<double>& v, double mean, double sd) {
    double m = 0, s = 0, m4 = 0;
    for (double x : v) m += x / v.size();
    for (double x : v) s += (x - m) * (x - m) / (v.size() - 1);
    for (double x : v) m4 += std::pow(x - m, 4) / v.size();
    const double kurtosis = m4 / (s * s);  // 3 for a normal distribution
    s = std::sqrt(s);
    const double se_mean = sd / std::sqrt(n), se_std = sd * std::sqrt((kurtosis - 1) / (4.0 * n));
    std::printf("%-22s mean %.4f (Table 1 %.2f, 3 SE %.4f), std %.4f (Table 1 %.2f, 3 SE %.4f, kurtosis %.2f)\n", name,
                m, mean, 3 * se_mean, s, sd, 3 * se_std, kurtosis);
    EXPECT_NEAR(m, mean, 3 * se_mean) << name;
    EXPECT_NEAR(s, sd, 3 * se_std) << name;
  };
  check("compression strength", sigma, 0.11, 0.04);
  check("breakage force", fb, 0.28, 0.07);
  check("restitution", e, 0.31, 0.01);
  check("stiffness", k1, 0.87, 0.34);
}

// The DEM test (one sphere between platens, wall K1 = 2 K, at the test speed through the record's
// turning points) follows the fitted curve within 2 % of the peak force.
TEST(CompressionSimulation, ReproducesTheFittedCurveWithin2Percent) {
  SyntheticPellet p;
  p.cycles = 2;
  p.seed = 3;
  const CompressionCurve c = make_curve(p);
  ASSERT_TRUE(write_csv(c, temp("sim_pellet.csv")));
  auto f = fit_pellet(*read_compression_curve(temp("sim_pellet.csv")));
  ASSERT_TRUE(f.ok()) << f.status().message;
  std::vector<double> turning;
  for (const Cycle& cy : f->cycles) {
    if (cy.unload_end > 0) {
      turning.push_back(c.displacement[cy.unload_begin] - f->toe);
      turning.push_back(c.displacement[cy.unload_end] - f->toe);
    } else {
      turning.push_back(c.displacement[cy.load_end] - f->toe);
    }
  }
  dem::ContactLaw wall;
  wall.k_load = 2 * f->k_load;
  wall.restitution = f->restitution_stiffness;
  auto sim = simulate_compression(p.diameter, 1500.0, wall, turning, p.speed, 1e-6);
  ASSERT_TRUE(sim.ok()) << sim.status().message;
  const std::vector<double> model = walton_braun_along(sim->displacement, f->k_load, f->k_unload);
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    worst = std::max(worst, std::abs(sim->force[i] - model[i]));
    peak = std::max(peak, model[i]);
  }
  std::printf(
      "simulated test: %llu steps, max |F_sim - F_fit| = %.4f %% of %.3f N; loading time / contact period = %.0f\n",
      static_cast<unsigned long long>(sim->steps), 100 * worst / peak, peak,
      (turning.front() / p.speed) / sim->contact_period);
  EXPECT_LT(worst / peak, 0.02);
  EXPECT_GT(peak, 0.9 * p.breakage_force);  // it went all the way
}

TEST(ImpactRestitution, EqualsEq4WithoutDampingFallsWithItAndIsMatchedOnRequest) {
  dem::ContactLaw law;
  law.k_load = 870;
  law.restitution = 0.31;
  for (bool wall : {false, true}) {
    auto e = simulate_restitution(0.0018, 1500, law, wall);
    ASSERT_TRUE(e.ok());
    EXPECT_NEAR(*e, 0.31, 0.31 * 0.005) << (wall ? "wall" : "pair");  // 10 steps per quarter-period: < 0.5 %
  }
  dem::ContactLaw damped = law;
  damped.normal_damping_ratio = 0.1;
  auto ed = simulate_restitution(0.0018, 1500, damped, false);
  ASSERT_TRUE(ed.ok());
  EXPECT_LT(*ed, 0.29);
  auto by_k2 = match_restitution(0.31, 0.0018, 1500, damped, false, RestitutionKnob::unloading_stiffness);
  ASSERT_TRUE(by_k2.ok()) << by_k2.status().message;
  EXPECT_GT(by_k2->restitution, 0.31);
  EXPECT_NEAR(*simulate_restitution(0.0018, 1500, *by_k2, false), 0.31, 1e-3);
  dem::ContactLaw high = law;
  high.restitution = 0.5;
  auto by_damping = match_restitution(0.31, 0.0018, 1500, high, false, RestitutionKnob::damping);
  ASSERT_TRUE(by_damping.ok()) << by_damping.status().message;
  EXPECT_NEAR(*simulate_restitution(0.0018, 1500, *by_damping, false), 0.31, 1e-3);
  std::printf("effective e with zeta 0.1: %.4f; matched by CoR %.4f or by zeta %.4f (CoR 0.5)\n", *ed,
              by_k2->restitution, by_damping->normal_damping_ratio);
  dem::ContactLaw low = law;
  low.restitution = 0.2;
  EXPECT_NE(
      match_restitution(0.31, 0.0018, 1500, low, false, RestitutionKnob::damping).status().message.find("raise CoR"),
      std::string::npos);
}

TEST(CompressionRecord, BadRecordsAreRefusedNamingFileLineAndCause) {
  auto error_of = [](const std::string& name, const std::string& text) {
    const std::string path = temp(name);
    std::ofstream(path) << text;
    auto c = read_compression_curve(path);
    if (!c) return c.status().message;
    auto f = fit_pellet(*c);
    return f ? std::string("accepted") : f.status().message;
  };
  std::string rising = "displacement_mm,force_N\n";  // loading only, never unloaded, never broken
  for (int i = 0; i < 50; ++i) rising += std::to_string(0.01 * i) + "," + std::to_string(0.87 * 0.01 * i) + "\n";
  std::string msg = error_of("rising.csv", rising);
  EXPECT_NE(msg.find("rising.csv:51: no unloading branch"), std::string::npos) << msg;

  std::string back = "displacement_mm,force_N\n";  // the platen goes back 20 um and forward again
  for (int i = 0; i < 20; ++i) back += std::to_string(0.01 * i) + "," + std::to_string(0.0087 * i) + "\n";
  back += "0.185,0.1609\n";  // line 22: back by 5 um (beyond the 0.8 um jitter, short of a 7.8 um unloading)
  for (int i = 20; i < 40; ++i) back += std::to_string(0.01 * i) + "," + std::to_string(0.0087 * i) + "\n";
  for (int i = 40; i >= 0; --i)
    back += std::to_string(0.01 * i) + "," + std::to_string(std::max(0.0, 0.087 * (i - 36))) + "\n";
  msg = error_of("back.csv", back);
  EXPECT_NE(msg.find("back.csv:22: the loading displacement is not monotonic"), std::string::npos) << msg;

  msg = error_of("nounit.csv", "displacement,force\n0,0\n");
  EXPECT_NE(msg.find("nounit.csv:1: column 'displacement' has no unit"), std::string::npos) << msg;
  msg = error_of("lbf.txt", "Test Speed: 0.1 mm/sec\nForce (lbf)\tDistance (mm)\n0\t0\n");
  EXPECT_NE(msg.find("lbf.txt:2: column 'Force (lbf)': unknown force unit 'lbf'"), std::string::npos) << msg;
  msg = error_of("inch.csv", "displacement [in],force [N]\n0,0\n");
  EXPECT_NE(msg.find("inch.csv:1:"), std::string::npos);
  EXPECT_NE(msg.find("unknown length unit 'in'"), std::string::npos) << msg;
  msg = error_of("noforce.csv", "displacement_mm,time_s\n0,0\n");
  EXPECT_NE(msg.find("noforce.csv:1: no force column"), std::string::npos) << msg;
  msg = error_of("nan.csv", "displacement_mm,force_N\n0,0\n0.1,abc\n");
  EXPECT_NE(msg.find("nan.csv:3: not a number"), std::string::npos) << msg;
  msg = error_of("speed.txt", "Test Speed: 0.1 furlongs\nForce (N)\tDistance (mm)\n");
  EXPECT_NE(msg.find("speed.txt:1: test speed: unknown or missing unit"), std::string::npos) << msg;
  msg = error_of("headless.csv", "0,0\n0.1,0.1\n");
  EXPECT_NE(msg.find("headless.csv:1: data before the column header"), std::string::npos) << msg;
  EXPECT_NE(read_compression_curve(temp("missing.csv")).status().message.find("cannot open"), std::string::npos);
  EXPECT_FALSE(parse_calibrate_arguments({"compression", "a.csv", "--damping", "-1"}).ok());
  EXPECT_NE(parse_calibrate_arguments({"compression", "a.csv", "--match-restitution", "K1"})
                .status()
                .message.find("K2 or damping"),
            std::string::npos);
  EXPECT_FALSE(parse_calibrate_arguments({"compression"}).ok());
}

}  // namespace
}  // namespace calibration
