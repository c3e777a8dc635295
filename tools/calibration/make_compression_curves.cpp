// make_compression_curves --out DIR [--pellets N] [--seed S] [--format csv|ta|mixed]
//                         [--style example|analyser] [--header value|name|mixed]
//
// Writes N synthetic compression records of pellets drawn from the seed's Table 1 and the truth
// they were drawn from (DIR/truth.csv). No measured curves ship with the seed; these stand in for
// a Texture Analyzer data set. Per pellet, independently (log-normal, matching Table 1's mean and
// standard deviation exactly): K1 (0.87 +- 0.34 N/mm), e (0.31 +- 0.01; K2 = K1/e^2), breakage
// force F_b (0.28 +- 0.07 N) and compression strength sigma (0.11 +- 0.04 MPa); the diameter then
// follows from sigma = 4 F_b / (pi d^2), so force and diameter are drawn together and the strength
// spread is Table 1's. The test: a 15-25 um seating toe, loading at 0.1 mm/s (500 samples/s) to
// half the breakage force, unloading past zero force, reloading to breakage; force noise 0.5 mN,
// displacement noise 0.05 um. Every third pellet has a 2 s dwell with 10 % relaxation, every
// fourth two cycles, every fifth an unloading record that stops at 5 % of the peak force.
// --format mixed (default) writes even pellets as CSV and odd ones as analyser text exports.
// --style analyser: records closer to a real analyser's: force noise 2 mN + 0.4 % of the force, a
// Hertz-like toe (F ~ x^1.5 until it meets the linear loading) and a third of the pellets loaded
// and unloaded without breaking (truth.csv: broken = 0, no breakage force); the same pellets as
// --style example for the same seed. --header name writes the units of the settings lines in
// brackets after the name (`Pellet diameter (mm): 1.199`), mixed alternates every other pair.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "synthetic_curve.hpp"

int main(int argc, char** argv) {
  std::string out, format = "mixed", style = "example", header = "value";
  int pellets = 12;
  unsigned long long seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (a == "--pellets" && i + 1 < argc)
      pellets = std::atoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--format" && i + 1 < argc)
      format = argv[++i];
    else if (a == "--style" && i + 1 < argc)
      style = argv[++i];
    else if (a == "--header" && i + 1 < argc)
      header = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: make_compression_curves --out DIR [--pellets N] [--seed S] [--format csv|ta|mixed] "
                   "[--style example|analyser] [--header value|name|mixed]\n");
      return 2;
    }
  }
  if (out.empty() || pellets < 1 || pellets > 100000 || (format != "csv" && format != "ta" && format != "mixed") ||
      (style != "example" && style != "analyser") || (header != "value" && header != "name" && header != "mixed")) {
    std::fprintf(stderr,
                 "make_compression_curves: --out is needed, --pellets in [1, 100000], --format csv|ta|mixed, "
                 "--style example|analyser, --header value|name|mixed\n");
    return 2;
  }
  const calibration::RecordStyle record_style =
      style == "analyser" ? calibration::RecordStyle::analyser_like() : calibration::RecordStyle{};
  std::filesystem::create_directories(out);
  std::FILE* truth = std::fopen((out + "/truth.csv").c_str(), "w");
  if (!truth) {
    std::fprintf(stderr, "make_compression_curves: cannot write %s/truth.csv\n", out.c_str());
    return 1;
  }
  std::fprintf(
      truth,
      "file,diameter_mm,K1_N_per_mm,K2_N_per_mm,e,breakage_force_N,strength_MPa,toe_mm,cycles,dwell_s,unload_stop,"
      "broken\n");
  std::mt19937_64 rng(seed);
  for (int k = 0; k < pellets; ++k) {
    double strength = 0;
    const calibration::SyntheticPellet p = calibration::draw_table1_pellet(rng, k, strength, record_style);
    const double e = std::sqrt(p.k_load / p.k_unload);
    const calibration::CompressionCurve c = calibration::make_curve(p);
    const bool ta = format == "ta" || (format == "mixed" && k % 2 == 1);
    char name[64];
    std::snprintf(name, sizeof name, "pellet_%03d.%s", k + 1, ta ? "txt" : "csv");
    const std::string path = out + "/" + name;
    const auto h = header == "name" || (header == "mixed" && k % 4 >= 2) ? calibration::HeaderStyle::unit_after_name
                                                                         : calibration::HeaderStyle::unit_after_value;
    if (!(ta ? calibration::write_ta_export(c, path, h) : calibration::write_csv(c, path, h))) {
      std::fprintf(stderr, "make_compression_curves: cannot write %s\n", path.c_str());
      return 1;
    }
    const bool broken = p.breakage_force > 0;
    char fb[32] = "", sigma[32] = "";
    if (broken) {
      std::snprintf(fb, sizeof fb, "%.6f", p.breakage_force);
      std::snprintf(sigma, sizeof sigma, "%.6f", 1e-6 * strength);
    }
    std::fprintf(truth, "%s,%.6f,%.6f,%.6f,%.6f,%s,%s,%.6f,%d,%g,%g,%d\n", name, 1e3 * p.diameter, 1e-3 * p.k_load,
                 1e-3 * p.k_unload, e, fb, sigma, 1e3 * p.toe, p.cycles, p.dwell_s, p.unload_stop, broken ? 1 : 0);
  }
  std::fclose(truth);
  std::fprintf(stderr, "make_compression_curves: %d records and truth.csv in %s\n", pellets, out.c_str());
  return 0;
}
