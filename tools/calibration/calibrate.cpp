#include "calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "atomic_file.hpp"
#include "compression_curve.hpp"
#include "compression_fit.hpp"
#include "compression_sim.hpp"

namespace calibration {
namespace {

struct MeanStd {
  double mean = 0, std = 0;
  std::size_t n = 0;
};
MeanStd mean_std(const std::vector<double>& v) {
  MeanStd m;
  m.n = v.size();
  if (v.empty()) return m;
  for (double x : v) m.mean += x / static_cast<double>(v.size());
  if (v.size() > 1) {
    for (double x : v) m.std += (x - m.mean) * (x - m.mean);
    m.std = std::sqrt(m.std / static_cast<double>(v.size() - 1));  // sample standard deviation
  }
  return m;
}
std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }
std::string g(double v, int precision = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", precision, v);
  return b;
}

}  // namespace

std::vector<double> walton_braun_along(const std::vector<double>& travel, double k_load, double k_unload) {
  std::vector<double> f(travel.size());
  double d_max = 0;
  for (std::size_t i = 0; i < travel.size(); ++i) {
    const double d = travel[i];
    if (d >= d_max) {
      d_max = std::max(d_max, d);
      f[i] = std::max(0.0, k_load * d);
    } else {
      f[i] = std::max(0.0, k_unload * (d - d_max * (1.0 - k_load / k_unload)));
    }
  }
  return f;
}

dem::Result<CalibrateOptions> parse_calibrate_arguments(const std::vector<std::string>& args) {
  CalibrateOptions o;
  auto bad = [](const std::string& why) { return dem::Status::error(dem::StatusCode::invalid_parameter, why); };
  if (args.empty() || args[0] != "compression") return bad("calibrate: expected 'compression FILE...'");
  for (std::size_t i = 1; i < args.size(); ++i) {
    auto number = [&](const char* flag, double lo, double hi, double& out) -> dem::Status {
      if (i + 1 >= args.size()) return bad(std::string(flag) + " needs a value");
      char* end = nullptr;
      const double v = std::strtod(args[++i].c_str(), &end);
      if (*end != '\0' || !(v >= lo && v <= hi))
        return bad(std::string(flag) + ": '" + args[i] + "' is not a number in [" + g(lo) + ", " + g(hi) + "]");
      out = v;
      return dem::Status::success();
    };
    dem::Status s;
    if (args[i] == "--out") {
      if (i + 1 >= args.size()) return bad("--out needs a value");
      o.out_dir = args[++i];
    } else if (args[i] == "--density") {
      s = number("--density", 1.0, 1e5, o.density);
    } else if (args[i] == "--damping") {
      s = number("--damping", 0.0, 10.0, o.damping);
    } else if (args[i] == "--sim-speed") {  // mm/s
      s = number("--sim-speed", 1e-6, 1e4, o.sim_speed);
      o.sim_speed *= 1e-3;
    } else if (args[i] == "--cor") {
      s = number("--cor", 1e-3, 1.0, o.cor);
    } else if (args[i] == "--match-restitution") {
      if (i + 1 >= args.size()) return bad("--match-restitution needs K2 or damping");
      o.match = args[++i];
      if (o.match != "K2" && o.match != "damping")
        return bad("--match-restitution: '" + o.match + "' is not K2 or damping");
    } else if (args[i] == "--no-simulation") {
      o.simulate = false;
    } else if (args[i] == "--no-figures") {
      o.figures = false;
    } else if (!args[i].empty() && args[i][0] == '-') {
      return bad("calibrate: unknown option '" + args[i] + "'");
    } else {
      o.files.push_back(args[i]);
    }
    if (!s.ok()) return s;
  }
  if (o.files.empty()) return bad("calibrate compression: no files given");
  return o;
}

dem::Status calibrate_compression(const CalibrateOptions& o, const std::function<void(const std::string&)>& progress) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.out_dir + "/curves", ec);
  if (ec)
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              "--out: cannot create '" + o.out_dir + "/curves': " + ec.message());
  std::vector<PelletFit> fits;
  std::vector<CompressionCurve> curves;
  // every output is written whole (temporary, fsync, rename) and checked; the failures are
  // gathered so that one message names every file not written
  std::vector<std::string> failed;
  auto commit = [&](const dem_tools::AtomicFile& file) {
    if (const dem::Status st = file.commit(); !st.ok()) failed.push_back(st.message);
  };
  for (const std::string& file : o.files) {
    auto c = read_compression_curve(file);
    if (!c) return c.status();
    auto f = fit_pellet(*c);
    if (!f) return f.status();
    progress("calibrate: " + file + ": K1 = " + g(1e-3 * f->k_load, 4) + " N/mm" +
             (f->has_unloading ? ", K2 = " + g(1e-3 * f->k_unload, 4) + " N/mm, e = " + g(f->restitution_stiffness, 3) +
                                     " (energy " + g(f->restitution_energy, 3) + ")"
                               : "") +
             (f->broken ? ", breaks at " + g(f->breakage_force, 3) + " N" : ""));
    fits.push_back(std::move(f).value());
    curves.push_back(std::move(c).value());
  }
  // a record whose K1 is "toe only" (too little linear loading to pin it) is left out of K1's and
  // e's means (e = sqrt(K1/K2)) and counted; if every record is, all are used with a warning
  std::size_t toe_only = 0;
  for (const PelletFit& f : fits) toe_only += f.k1_toe_only ? 1 : 0;
  const bool use_flagged = toe_only == fits.size();
  if (toe_only)
    progress("calibrate: " + std::to_string(toe_only) + " of " + std::to_string(fits.size()) +
             " records have K1 from the toe only (too little linear loading; k1_fit = toe only in pellets.csv): " +
             (use_flagged ? "warning: every record is, all are used for K1 and e" : "left out of K1 and e"));
  std::vector<double> k1, k2, e, e_energy, fb, strength, diameter;
  for (const PelletFit& f : fits) {
    const bool k1_counts = !f.k1_toe_only || use_flagged;
    if (k1_counts) k1.push_back(f.k_load);
    if (f.has_unloading) k2.push_back(f.k_unload);
    if (f.has_unloading && k1_counts) e.push_back(f.restitution_stiffness), e_energy.push_back(f.restitution_energy);
    if (f.broken) fb.push_back(f.breakage_force);
    if (f.broken && f.strength > 0) strength.push_back(f.strength);
    if (f.diameter > 0) diameter.push_back(f.diameter);
  }
  const MeanStd K1 = mean_std(k1), K2 = mean_std(k2), E = mean_std(e), EW = mean_std(e_energy), FB = mean_std(fb),
                S = mean_std(strength), D = mean_std(diameter);
  if (E.n == 0) progress("calibrate: warning: no record has an unloading branch: no restitution, CoR left out");

  // per pellet: the simulated test and the residuals
  std::vector<double> sim_vs_fit(fits.size(), NAN), sim_vs_measured(fits.size(), NAN),
      fit_vs_measured(fits.size(), NAN);
  for (std::size_t k = 0; k < fits.size(); ++k) {
    const PelletFit& f = fits[k];
    const CompressionCurve& c = curves[k];
    // the fitted curve along the measured path, from the toe
    std::vector<double> travel;
    for (double d : c.displacement) travel.push_back(d - f.toe);
    const double k2 = f.has_unloading ? f.k_unload : f.k_load;
    const std::vector<double> fitted = walton_braun_along(travel, f.k_load, k2);
    const std::size_t last = f.broken ? f.cycles.back().load_end : c.force.size() - 1;
    double ss = 0;
    std::size_t nn = 0;
    for (std::size_t i = 0; i <= last; ++i)
      if (travel[i] > 0) ss += (c.force[i] - fitted[i]) * (c.force[i] - fitted[i]), ++nn;
    fit_vs_measured[k] = nn ? std::sqrt(ss / static_cast<double>(nn)) : NAN;
    std::vector<double> sim_at(c.force.size(), NAN);  // the simulated force at the measured samples
    auto write_measured = [&]() {
      dem_tools::AtomicFile m(o.out_dir + "/curves/" + stem(f.source) + "_measured.csv");
      m << "displacement_from_toe_mm,force_N,fitted_force_N,fit_residual_N,simulated_force_N,sim_residual_N\n";
      for (std::size_t i = 0; i <= last; ++i) {
        m << 1e3 * travel[i] << "," << c.force[i] << "," << fitted[i] << "," << c.force[i] - fitted[i] << ",";
        if (std::isfinite(sim_at[i]))
          m << sim_at[i] << "," << c.force[i] - sim_at[i];
        else
          m << ",";
        m << "\n";
      }
      commit(m);
    };
    if (!o.simulate) {
      write_measured();
      continue;
    }
    // turning points of the record, from the toe
    std::vector<double> turning;
    for (const Cycle& cy : f.cycles) {
      if (cy.unload_begin > 0 || cy.unload_end > 0) {
        turning.push_back(c.displacement[cy.unload_begin] - f.toe);
        turning.push_back(std::max(0.0, c.displacement[cy.unload_end] - f.toe));
      } else {
        turning.push_back(c.displacement[cy.load_end] - f.toe);
      }
    }
    const double d = f.diameter > 0 ? f.diameter : (D.n ? D.mean : 0.002);
    dem::ContactLaw wall;
    wall.k_load = 2.0 * f.k_load;  // half-contact picture: each platen contact is twice as stiff
    wall.restitution = f.has_unloading ? f.restitution_stiffness : 1.0;
    wall.normal_damping_ratio = o.damping;
    const double speed = o.sim_speed > 0 ? o.sim_speed : (f.test_speed > 0 ? f.test_speed : 1e-4);
    auto sim = simulate_compression(d, o.density, wall, turning, speed, std::max(0.2e-6, 1e-3 * turning.front()));
    if (!sim) return dem::Status::error(sim.status().code, f.source + ": simulated test: " + sim.status().message);
    const std::vector<double> model = walton_braun_along(sim->displacement, f.k_load, k2);
    double worst = 0;
    for (std::size_t i = 0; i < model.size(); ++i) worst = std::max(worst, std::abs(sim->force[i] - model[i]));
    sim_vs_fit[k] = worst / f.peak_force;
    // the simulated force at the measured samples: same branch (segment of the path), interpolated
    const std::vector<int>& seg_sim = sim->segment;
    std::vector<int> seg_meas(c.force.size(), 0);
    {
      std::size_t s = 0, ci = 0;
      for (std::size_t i = 0; i < c.force.size(); ++i) {
        while (ci < f.cycles.size()) {
          const Cycle& cy = f.cycles[ci];
          const bool has_un = cy.unload_begin > 0 || cy.unload_end > 0;
          if (i <= cy.unload_begin || (!has_un && i <= cy.load_end)) {
            s = 2 * ci;
            break;
          }
          if (has_un && i <= cy.unload_end) {
            s = 2 * ci + 1;
            break;
          }
          ++ci;
        }
        seg_meas[i] = static_cast<int>(s);
      }
    }
    dem_tools::AtomicFile sf(o.out_dir + "/curves/" + stem(f.source) + "_simulated.csv");
    sf << "displacement_from_toe_mm,force_N\n";
    for (std::size_t i = 0; i < sim->force.size(); ++i)
      sf << 1e3 * sim->displacement[i] << "," << sim->force[i] << "\n";
    commit(sf);
    double ssm = 0;
    std::size_t nm = 0;
    for (std::size_t i = 0; i <= last; ++i) {
      if (travel[i] <= 0) continue;
      // nearest simulated sample pair on the same segment
      double best = NAN, dist = 1e9;
      for (std::size_t j = 1; j < sim->force.size(); ++j) {
        if (seg_sim[j] != seg_meas[i] || seg_sim[j - 1] != seg_meas[i]) continue;
        const double a = sim->displacement[j - 1], b = sim->displacement[j];
        if ((travel[i] - a) * (travel[i] - b) <= 0 && a != b) {
          best = sim->force[j - 1] + (travel[i] - a) / (b - a) * (sim->force[j] - sim->force[j - 1]);
          dist = 0;
          break;
        }
        if (std::abs(travel[i] - b) < dist) dist = std::abs(travel[i] - b), best = sim->force[j];
      }
      if (std::isfinite(best)) ssm += (c.force[i] - best) * (c.force[i] - best), ++nm, sim_at[i] = best;
    }
    write_measured();
    sim_vs_measured[k] = nm ? std::sqrt(ssm / static_cast<double>(nm)) : NAN;
    progress("calibrate: " + f.source + ": simulated test (" + std::to_string(sim->steps) + " steps at " +
             g(1e3 * speed, 3) + " mm/s): max |F_sim - F_fit| = " + g(100 * sim_vs_fit[k], 3) +
             " % of the peak force, RMS |F_sim - F_measured| = " + g(1e3 * sim_vs_measured[k], 3) + " mN");
  }

  {  // Table 1's layout, the values as the curves show them
    dem_tools::AtomicFile t(o.out_dir + "/table1.csv");
    t << "# Table 1 layout from " << fits.size()
      << " records (spheronizer calibrate compression); strength = 4 F_b / (pi d^2)";
    if (toe_only && !use_flagged)
      t << "; stiffness and restitution without the " << toe_only << " record(s) whose K1 is toe only";
    t << "\n";
    t << "parameter,unit,mean,std\n";
    auto row = [&](const char* name, const char* unit, const MeanStd& m, double scale) {
      if (m.n) t << name << "," << unit << "," << g(m.mean * scale) << "," << g(m.std * scale) << "\n";
    };
    row("compression_strength", "MPa", S, 1e-6);
    row("breakage_force", "N", FB, 1.0);
    row("equivalent_coefficient_of_restitution", "-", E, 1.0);
    row("stiffness", "N/mm", K1, 1e-3);
    commit(t);
  }
  {
    dem_tools::AtomicFile p(o.out_dir + "/pellets.csv");
    p << "file,diameter_mm,cycles,toe_mm,K1_N_per_mm,loading_r2,peak_force_N,delta_max_mm,K2_N_per_mm,delta0_mm,"
         "delta0_model_mm,e_stiffness,e_energy,dwell_relaxation_N,unload_end_force_N,broken,breakage_force_N,"
         "strength_MPa,test_speed_mm_per_s,fit_rms_residual_N,sim_max_dev_from_fit_rel,sim_rms_residual_N,noise_floor_"
         "N,"
         "noise_rel,loading_fit_from_N,k1_fit,k1_line_rel_se,toe_exponent,K2_fit_samples\n";
    for (std::size_t k = 0; k < fits.size(); ++k) {
      const PelletFit& f = fits[k];
      auto opt = [](bool have, double v) { return have ? g(v) : std::string(); };
      p << f.source << "," << opt(f.diameter > 0, 1e3 * f.diameter) << "," << f.cycles.size() << "," << g(1e3 * f.toe)
        << "," << g(1e-3 * f.k_load) << "," << g(f.loading_r2) << "," << g(f.peak_force) << ","
        << g(1e3 * f.overlap_max) << "," << opt(f.has_unloading, 1e-3 * f.k_unload) << ","
        << opt(f.has_unloading, 1e3 * f.residual) << "," << opt(f.has_unloading, 1e3 * f.residual_model) << ","
        << opt(f.has_unloading, f.restitution_stiffness) << "," << opt(f.has_unloading, f.restitution_energy) << ","
        << opt(f.has_unloading, f.dwell_relaxation) << "," << opt(f.has_unloading, f.unload_end_force) << ","
        << (f.broken ? 1 : 0) << "," << opt(f.broken, f.breakage_force) << "," << opt(f.strength > 0, 1e-6 * f.strength)
        << "," << opt(f.test_speed > 0, 1e3 * f.test_speed) << "," << g(fit_vs_measured[k]) << ","
        << opt(std::isfinite(sim_vs_fit[k]), sim_vs_fit[k]) << ","
        << opt(std::isfinite(sim_vs_measured[k]), sim_vs_measured[k]) << "," << g(f.noise.floor) << ","
        << g(f.noise.rel) << "," << g(f.loading_from) << "," << (f.k1_toe_only ? "toe only" : "toe+line") << ","
        << opt(std::isfinite(f.k1_line_se), f.k1_line_se) << "," << opt(f.toe_exponent > 0, f.toe_exponent) << ","
        << f.unloading_samples << "\n";
    }
    commit(p);
  }
  // the contact values and the impact check
  const double d_mean = D.n ? D.mean : 0.002;
  // the contact's eq. 4 e: the calibrated one, or --cor (then --match-restitution damping can bring
  // the effective e down to the calibrated one)
  double e_eff_pair = NAN, e_eff_wall = NAN, cor = E.n ? (o.cor > 0 ? o.cor : E.mean) : 1.0, damping = o.damping;
  if (E.n) {
    dem::ContactLaw pair, wall;
    pair.k_load = K1.mean, wall.k_load = 2.0 * K1.mean;
    pair.restitution = wall.restitution = cor;
    pair.normal_damping_ratio = wall.normal_damping_ratio = damping;
    auto ep = simulate_restitution(d_mean, o.density, pair, false);
    auto ew = simulate_restitution(d_mean, o.density, wall, true);
    if (!ep || !ew) return !ep ? ep.status() : ew.status();
    e_eff_pair = *ep, e_eff_wall = *ew;
    progress("calibrate: impact at 0.5 m/s with damping " + g(damping, 3) + ": effective e = " + g(e_eff_pair, 4) +
             " (pair), " + g(e_eff_wall, 4) + " (wall) with CoR " + g(cor, 4) +
             " against sqrt(K1/K2) = " + g(E.mean, 4));
    if (!o.match.empty()) {
      auto adjusted =
          match_restitution(E.mean, d_mean, o.density, pair, false,
                            o.match == "K2" ? RestitutionKnob::unloading_stiffness : RestitutionKnob::damping);
      if (!adjusted)
        return o.match == "damping" ? dem::Status::error(adjusted.status().code,
                                                         adjusted.status().message +
                                                             "; give the contact a higher eq. 4 e with --cor (above " +
                                                             g(E.mean, 4) + ")")
                                    : adjusted.status();
      auto check = simulate_restitution(d_mean, o.density, *adjusted, false);
      if (!check) return check.status();
      dem::ContactLaw wall_adjusted = *adjusted;  // the wall's law with the matched CoR and damping
      wall_adjusted.k_load = wall.k_load;
      auto check_wall = simulate_restitution(d_mean, o.density, wall_adjusted, true);
      if (!check_wall) return check_wall.status();
      e_eff_wall = *check_wall;
      progress("calibrate: matched: CoR " + g(cor, 5) + " -> " + g(adjusted->restitution, 5) + ", damping " +
               g(damping, 4) + " -> " + g(adjusted->normal_damping_ratio, 5) + ": effective e = " + g(*check, 5) +
               " (pair), " + g(e_eff_wall, 5) + " (wall)");
      cor = adjusted->restitution, damping = adjusted->normal_damping_ratio, e_eff_pair = *check;
    }
  }
  {
    dem_tools::AtomicFile t(o.out_dir + "/contact.toml");
    t << "# Contact parameters from " << fits.size() << " compression records (spheronizer calibrate compression).\n"
      << "# Convention (half-contact picture): the platen test loads two pellet-platen contacts in series, so the\n"
      << "# measured stiffness K is half a pellet-platen contact's: ST_wall = 2 K; a pellet-pellet contact is two\n"
      << "# such halves in series: ST = K. The seed used the measured stiffness for both (ST_wall = ST = K; REF\n"
      << "# 0.8 N/mm against Table 1's 0.87): to run as the seed did, set ST_wall = ST.\n"
      << "# Measured: K = " << g(1e-3 * K1.mean, 4) << " +- " << g(1e-3 * K1.std, 3) << " N/mm (" << K1.n
      << " records)";
    if (E.n)
      t << ", e = sqrt(K1/K2) = " << g(E.mean, 4) << " +- " << g(E.std, 3) << ", energy e = " << g(EW.mean, 4)
        << "\n# Impact check (d = " << g(1e3 * d_mean, 3) << " mm, 0.5 m/s): effective e = " << g(e_eff_pair, 4)
        << " (pair), " << g(e_eff_wall, 4) << " (wall) with damping " << g(damping, 4);
    if (D.n)
      t << "\n# Mean pellet diameter of the records: " << g(1e3 * D.mean, 4) << " mm (PS = " << g(0.5e3 * D.mean, 4)
        << " mm, not set here)";
    t << "\n[process]\nST = " << g(1e-3 * K1.mean)
      << "        # particle-particle K1 [N/mm]\nST_wall = " << g(2e-3 * K1.mean) << "   # particle-wall K1 [N/mm]\n";
    if (E.n) t << "CoR = " << g(cor) << "\n";
    t << "\n[material]\ndamping = " << g(damping) << "\n";
    commit(t);
  }
  {
    dem_tools::AtomicFile j(o.out_dir + "/calibration.json");
    j << "{\n  \"records\": " << fits.size() << ",\n  \"K1_N_per_mm\": {\"mean\": " << g(1e-3 * K1.mean)
      << ", \"std\": " << g(1e-3 * K1.std) << ", \"n\": " << K1.n << ", \"toe_only\": " << toe_only
      << "},\n  \"K2_N_per_mm\": {\"mean\": " << g(1e-3 * K2.mean) << ", \"std\": " << g(1e-3 * K2.std)
      << ", \"n\": " << K2.n << "},\n  \"e_stiffness\": {\"mean\": " << g(E.mean) << ", \"std\": " << g(E.std)
      << "},\n  \"e_energy\": {\"mean\": " << g(EW.mean) << ", \"std\": " << g(EW.std)
      << "},\n  \"breakage_force_N\": {\"mean\": " << g(FB.mean) << ", \"std\": " << g(FB.std) << ", \"n\": " << FB.n
      << "},\n  \"strength_MPa\": {\"mean\": " << g(1e-6 * S.mean) << ", \"std\": " << g(1e-6 * S.std)
      << ", \"n\": " << S.n << "},\n  \"effective_e_pair\": " << (std::isfinite(e_eff_pair) ? g(e_eff_pair) : "null")
      << ",\n  \"effective_e_wall\": " << (std::isfinite(e_eff_wall) ? g(e_eff_wall) : "null")
      << ",\n  \"CoR\": " << g(cor) << ",\n  \"damping\": " << g(damping) << "\n}\n";
    commit(j);
  }
  if (!failed.empty()) {
    std::string why = "calibrate: " + std::to_string(failed.size()) + " output file(s) not written: ";
    for (std::size_t k = 0; k < failed.size(); ++k) why += (k ? "; " : "") + failed[k];
    return dem::Status::error(dem::StatusCode::invalid_state, why);
  }
  progress("calibrate: K1 = " + g(1e-3 * K1.mean, 4) + " +- " + g(1e-3 * K1.std, 3) + " N/mm, e = " + g(E.mean, 4) +
           " +- " + g(E.std, 3) + ", F_b = " + g(FB.mean, 3) + " +- " + g(FB.std, 3) +
           " N, strength = " + g(1e-6 * S.mean, 3) + " +- " + g(1e-6 * S.std, 3) + " MPa; written to " + o.out_dir);
  if (o.figures) {
    const std::string plot =
        std::string("/usr/bin/python3 ") + DEM_TOOLS_DIR + "/plot_calibration.py '" + o.out_dir + "'";
    if (std::system(plot.c_str()) != 0)
      progress("calibrate: warning: figures not drawn (needs /usr/bin/python3 with matplotlib)");
  }
  return dem::Status::success();
}

}  // namespace calibration
