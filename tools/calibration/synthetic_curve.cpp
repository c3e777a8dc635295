#include "synthetic_curve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

namespace calibration {

namespace {
double lognormal(std::mt19937_64& rng, double mean, double sd) {
  const double s2 = std::log(1.0 + (sd / mean) * (sd / mean));
  std::normal_distribution<double> n(std::log(mean) - 0.5 * s2, std::sqrt(s2));
  return std::exp(n(rng));
}
}  // namespace

bool is_unbroken_pellet(int k) { return (k + k / 3) % 3 == 1; }

SyntheticPellet draw_table1_pellet(std::mt19937_64& rng, int k, double& strength, const RecordStyle& style) {
  SyntheticPellet p;
  std::uniform_real_distribution<double> toe(15e-6, 25e-6);
  p.k_load = 1e3 * lognormal(rng, 0.87, 0.34);
  const double e = lognormal(rng, 0.31, 0.01);
  p.k_unload = p.k_load / (e * e);
  p.breakage_force = lognormal(rng, 0.28, 0.07);
  strength = 1e6 * lognormal(rng, 0.11, 0.04);
  p.diameter = std::sqrt(4.0 * p.breakage_force / (M_PI * strength));
  p.cycle_force = 0.5 * p.breakage_force;
  p.toe = toe(rng);
  p.cycles = k % 4 == 3 ? 2 : 1;
  p.dwell_s = k % 3 == 2 ? 2.0 : 0.0;
  p.dwell_relaxation = k % 3 == 2 ? 0.10 : 0.0;
  p.unload_stop = k % 5 == 4 ? 0.05 : 0.0;
  p.seed = rng();
  p.force_noise = style.force_noise;
  p.force_noise_rel = style.force_noise_rel;
  p.toe_shape = style.toe_shape;
  if (style.some_unbroken && is_unbroken_pellet(k)) p.breakage_force = 0;
  return p;
}

CompressionCurve make_curve(const SyntheticPellet& p) {
  CompressionCurve c;
  c.source = "synthetic";
  c.diameter = p.diameter;
  c.test_speed = p.speed;
  std::mt19937_64 rng(p.seed);
  // force noise: a unit normal times sigma(F) (the same draws as N(0, force_noise) when the
  // relative part is 0)
  std::normal_distribution<double> fn(0.0, 1.0), dn(0.0, p.displacement_noise > 0 ? p.displacement_noise : 1.0);
  const bool force_noisy = p.force_noise > 0 || p.force_noise_rel > 0;
  const double step = p.speed / p.sample_rate;
  // the model in delta = x - toe, x = travel after first touch; the toe is a parabola that meets
  // the loading line with its value and slope at x = 2 toe
  double delta_max = 0, delta_0 = 0;  // plastic state
  bool unloaded_once = false;
  auto force_at = [&](double travel) {
    const double x = travel - p.gap, d = x - p.toe;
    if (x <= 0) return 0.0;
    if (!unloaded_once && p.toe_shape == ToeShape::parabolic && x < 2 * p.toe) return p.k_load * x * x / (4 * p.toe);
    if (!unloaded_once && p.toe_shape == ToeShape::hertz && x < 3 * p.toe)
      return p.k_load * x * std::sqrt(x) / (1.5 * std::sqrt(3 * p.toe));
    if (d >= delta_max) return p.k_load * d;
    return std::max(0.0, p.k_unload * (d - delta_0));
  };
  double t = 0, travel = 0;
  auto sample = [&](double f) {
    c.displacement.push_back(travel + (p.displacement_noise > 0 ? dn(rng) : 0.0));
    c.force.push_back(f + (force_noisy ? fn(rng) * (p.force_noise + p.force_noise_rel * std::abs(f)) : 0.0));
    c.time.push_back(t);
    c.line.push_back(c.line.size() + 4);  // after the two settings lines and the header
    t += 1.0 / p.sample_rate;
  };
  auto load_to = [&](double target) {  // advance until the force reaches target
    for (double f = force_at(travel); f < target; f = force_at(travel)) {
      sample(f);
      travel += step;
      delta_max = std::max(delta_max, travel - p.gap - p.toe);
    }
    delta_max = travel - p.gap - p.toe;  // the peak (on the K1 line)
  };
  auto unload = [&]() {
    const double f_peak = force_at(travel);
    delta_0 = delta_max * (1.0 - p.k_load / p.k_unload);
    unloaded_once = true;
    if (p.dwell_s > 0) {  // hold: the force relaxes; the unloading line passes through the relaxed force
      const int n = static_cast<int>(p.dwell_s * p.sample_rate);
      double relaxed = f_peak;
      for (int k = 0; k < n; ++k) {
        relaxed = f_peak * (1.0 - p.dwell_relaxation * (1.0 - std::exp(-3.0 * k / n)));
        sample(relaxed);
      }
      delta_0 = delta_max - relaxed / p.k_unload;
    } else {  // the platen reverses at a sample: the turning point is recorded
      sample(f_peak);
    }
    for (;;) {
      travel -= step;
      const double f = force_at(travel);
      if (p.unload_stop > 0 && f < p.unload_stop * f_peak) return;
      sample(f);
      if (f <= 0 && travel - p.gap - p.toe < delta_0 - 10e-6) return;  // 10 um past zero force
    }
  };
  for (int k = 0; k < p.cycles; ++k) {
    load_to(p.cycle_force * (1.0 + 0.25 * k));
    unload();
  }
  if (p.breakage_force > 0) {  // the last loading: K2 back to delta_max, on K1 to the breakage force
    load_to(p.breakage_force);
    for (int k = 0; k < 100; ++k) {  // the crushed pellet: down to 25 % of the breakage force
      sample(k < 4 ? p.breakage_force * (1.0 - 0.1875 * (k + 1)) : 0.25 * p.breakage_force);
      travel += step;
    }
  }
  return c;
}

bool write_csv(const CompressionCurve& c, const std::string& path, HeaderStyle h) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f,
               h == HeaderStyle::unit_after_value
                   ? "# diameter_mm: %.4f mm\n# test speed: %.4f mm/s\ndisplacement_mm,force_N,time_s\n"
                   : "# Pellet diameter (mm): %.4f\n# Test speed (mm/s): %.4f\ndisplacement_mm,force_N,time_s\n",
               1e3 * c.diameter, 1e3 * c.test_speed);
  for (std::size_t i = 0; i < c.force.size(); ++i)
    std::fprintf(f, "%.6f,%.6f,%.4f\n", 1e3 * c.displacement[i], c.force[i], c.time.empty() ? 0.0 : c.time[i]);
  return std::fclose(f) == 0;
}

bool write_ta_export(const CompressionCurve& c, const std::string& path, HeaderStyle h) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f,
               h == HeaderStyle::unit_after_value
                   ? "Project: synthetic pellets (tools/calibration, Walton-Braun model)\nTest Mode: Compression\n"
                     "Pre-Test Speed: 1.00 mm/sec\nTest Speed: %.2f mm/sec\nTrigger Force: 0.5 g\n"
                     "Sample Diameter: %.3f mm\n\nForce (g)\tDistance (mm)\tTime (sec)\n"
                   : "Project: synthetic pellets (tools/calibration, Walton-Braun model)\nTest Mode: Compression\n"
                     "Pre-Test Speed (mm/sec): 1.00\nTest Speed (mm/sec): %.2f\nTrigger Force (g): 0.5\n"
                     "Sample Diameter (mm): %.3f\n\nForce (g)\tDistance (mm)\tTime (sec)\n",
               1e3 * c.test_speed, 1e3 * c.diameter);
  for (std::size_t i = 0; i < c.force.size(); ++i)
    std::fprintf(f, "%.4f\t%.6f\t%.4f\n", c.force[i] / 9.80665e-3, 1e3 * c.displacement[i],
                 c.time.empty() ? 0.0 : c.time[i]);
  return std::fclose(f) == 0;
}

}  // namespace calibration
