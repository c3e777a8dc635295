#include "sweep.hpp"

#include "ranks.hpp"

#include "atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "directions.hpp"
#include "run.hpp"

namespace spheronizer {

const std::vector<SweepCase>& table2_cases() {
  static const std::vector<SweepCase> cases = {{"REF", {}},
                                               {"ROT+", {"ROT=1500"}},
                                               {"ROT-", {"ROT=500"}},
                                               {"LOAD+", {"LOAD=1200"}},
                                               {"LOAD-", {"LOAD=300"}},
                                               {"PS+", {"PS=2.4"}},
                                               {"PS-", {"PS=0.8"}},
                                               {"CoR+", {"CoR=0.5"}},
                                               {"CoR-", {"CoR=0.1"}},
                                               {"ST+", {"ST=1.6"}},
                                               {"ST-", {"ST=0.4"}},
                                               {"CoF+", {"CoF=1.5"}},
                                               {"CoF-", {"CoF=0.5"}}};
  return cases;
}

double relative_cost(const Config& c, const Config& ref) {
  auto cost = [](const Config& x) {
    const double m = x.density * 4.0 / 3.0 * M_PI * std::pow(x.pellet_radius, 3);
    const double k2 = std::max(x.stiffness, x.stiffness_wall) / (x.restitution * x.restitution);
    const double dt = 0.5 * M_PI * std::sqrt(0.5 * m / k2) / x.steps_per_quarter_period;
    return (x.load_kg / m) / dt;  // particles x steps per simulated second
  };
  return cost(c) / cost(ref);
}

namespace {
// The seed's Tables 3-4 (mean, std) for REF and the variations it tabulates (from
// shared/reference/seed_tables34_results.csv); CoR and CoF were run but not tabulated.
const std::map<std::string, std::map<std::string, std::pair<double, double>>>& seed_tables() {
  static const std::map<std::string, std::map<std::string, std::pair<double, double>>> t = [] {
    const char* csv = R"(quantity,REF,ROT-,ROT+,LOAD-,LOAD+,PS-,PS+,ST-,ST+
v_poloidal,0.186 0.196,0.147 0.135,0.209 0.236,0.214 0.220,0.164 0.172,0.151 0.153,0.209 0.215,0.184 0.185,0.189 0.204
v_toroidal,1.325 0.790,1.166 0.529,1.461 1.092,1.408 0.847,1.209 0.701,1.556 0.801,1.319 0.825,1.404 0.847,1.256 0.732
Ncp,3.368 2.116,3.096 1.890,3.100 2.020,5.462 4.212,1.820 1.014,8.446 5.022,2.834 1.824,2.976 2.106,3.594 2.374
Ncf,18.40 19.04,15.08 11.85,29.70 39.91,23.70 31.47,13.82 8.596,10.09 8.502,23.66 25.20,29.81 26.63,11.22 11.47
Ncw,1.859 2.363,1.353 1.549,2.460 4.125,2.934 4.186,1.121 1.094,1.052 0.981,2.258 3.043,1.946 2.797,1.812 1.977
Fcp,0.052 0.082,0.037 0.047,0.065 0.116,0.059 0.087,0.049 0.081,0.006 0.011,0.084 0.126,0.043 0.063,0.064 0.107
Fcf,0.217 0.171,0.135 0.100,0.333 0.264,0.200 0.168,0.215 0.163,0.055 0.039,0.284 0.227,0.149 0.110,0.304 0.257
Fcw,0.138 0.149,0.089 0.081,0.237 0.149,0.131 0.137,0.129 0.133,0.023 0.025,0.205 0.217,0.110 0.116,0.166 0.176
)";
    std::map<std::string, std::map<std::string, std::pair<double, double>>> m;
    std::istringstream in(csv);
    std::string line, cell;
    std::getline(in, line);
    std::vector<std::string> header;
    for (std::istringstream h(line); std::getline(h, cell, ',');) header.push_back(cell);
    while (std::getline(in, line)) {
      std::istringstream row(line);
      std::string quantity;
      std::getline(row, quantity, ',');
      for (std::size_t k = 1; std::getline(row, cell, ','); ++k) {
        std::istringstream v(cell);
        double mean = 0, sd = 0;
        v >> mean >> sd;
        m[quantity][header[k]] = {mean, sd};
      }
    }
    return m;
  }();
  return t;
}

/// Our (mean, std) of a quantity from a summary.json (a tiny reader for our own output).
bool our_value(const std::string& summary, const std::string& quantity, double& mean, double& sd) {
  static const std::map<std::string, std::pair<std::string, std::string>> where = {
      {"v_poloidal", {"\"velocity\"", "\"poloidal\""}}, {"v_toroidal", {"\"velocity\"", "\"toroidal\""}},
      {"Ncp", {"\"collision_rate\"", "\"particle\""}},  {"Ncf", {"\"collision_rate\"", "\"plate\""}},
      {"Ncw", {"\"collision_rate\"", "\"wall\""}},      {"Fcp", {"\"collision_force\"", "\"particle\""}},
      {"Fcf", {"\"collision_force\"", "\"plate\""}},    {"Fcw", {"\"collision_force\"", "\"wall\""}}};
  const auto w = where.find(quantity);
  if (w == where.end()) return false;
  const auto a = summary.find(w->second.first);
  if (a == std::string::npos) return false;
  const auto b = summary.find(w->second.second, a);
  const auto mm = summary.find("\"mean\": ", b), ss = summary.find("\"std\": ", b);
  if (b == std::string::npos || mm == std::string::npos || ss == std::string::npos) return false;
  mean = std::stod(summary.substr(mm + 8));
  sd = std::stod(summary.substr(ss + 7));
  return true;
}

/// Our block-averaged standard error of a quantity's mean, or -1 if the summary has none.
double our_standard_error(const std::string& summary, const std::string& quantity) {
  const auto a = summary.find("\"standard_error\"");
  if (a == std::string::npos) return -1.0;
  const auto k = summary.find("\"" + quantity + "\": ", a);
  if (k == std::string::npos) return -1.0;
  return std::stod(summary.substr(k + quantity.size() + 4));
}
/// A number of the summary's torus_shape ("height_at_wall_mm", ...), NaN if absent.
double shape_value(const std::string& summary, const std::string& key) {
  const auto a = summary.find("\"torus_shape\"");
  if (a == std::string::npos) return NAN;
  const auto k = summary.find("\"" + key + "\": ", a);
  if (k == std::string::npos) return NAN;
  return std::stod(summary.substr(k + key.size() + 4));
}

/// The seed's statements on the torus's shape (section 3.2), each as the directions it claims of
/// our height at the wall (H), width at the plate (W) and area (A) against REF. "barely" (LOAD):
/// H and W "same" by the tables' rule while A moves.
struct ShapeStatement {
  const char* text;
  const char* case_name;
  const char* quantity;  // H, W, A
  const char* direction;
};
const std::vector<ShapeStatement>& shape_statements() {
  static const std::vector<ShapeStatement> s = {
      {"higher ROT: greater axial expansion near the wall", "ROT+", "H", "up"},
      {"higher ROT: greater axial expansion near the wall", "ROT-", "H", "down"},
      {"higher ROT: smaller radial expansion near the plate", "ROT+", "W", "down"},
      {"higher ROT: smaller radial expansion near the plate", "ROT-", "W", "up"},
      {"loading barely affects the shape, only the volume", "LOAD+", "H", "same"},
      {"loading barely affects the shape, only the volume", "LOAD+", "W", "same"},
      {"loading barely affects the shape, only the volume", "LOAD+", "A", "up"},
      {"loading barely affects the shape, only the volume", "LOAD-", "H", "same"},
      {"loading barely affects the shape, only the volume", "LOAD-", "W", "same"},
      {"loading barely affects the shape, only the volume", "LOAD-", "A", "down"},
      {"smaller particles: slimmer and higher (PS+ read inversely: wider and lower)", "PS+", "W", "up"},
      {"smaller particles: slimmer and higher (PS+ read inversely: wider and lower)", "PS+", "H", "down"},
      {"smaller particles: slimmer and higher", "PS-", "W", "down"},
      {"smaller particles: slimmer and higher", "PS-", "H", "up"},
      {"smaller stiffness: greater axial expansion", "ST-", "H", "up"},
      {"larger stiffness: a wider torus", "ST+", "W", "up"},
  };
  return s;
}
}  // namespace

dem::Status sweep(const Config& base, const std::string& out_dir, const std::vector<std::string>& only,
                  const std::function<void(const std::string&)>& progress) {
  namespace fs = std::filesystem;
  struct Planned {
    SweepCase c;
    Config config;
    double cost;
  };
  std::vector<Planned> plan;
  for (const SweepCase& c : table2_cases()) {
    if (!only.empty() && std::find(only.begin(), only.end(), c.name) == only.end()) continue;
    Config cfg = base;
    for (const std::string& s : c.settings)
      if (dem::Status st = apply_set(cfg, s); !st.ok()) return st;
    if (dem::Status st = check_config(cfg); !st.ok()) return dem::Status::error(st.code, c.name + ": " + st.message);
    cfg.out_dir = out_dir + "/" + c.name;
    plan.push_back({c, cfg, relative_cost(cfg, base)});
  }
  for (const std::string& name : only)
    if (std::none_of(table2_cases().begin(), table2_cases().end(), [&](const SweepCase& c) { return c.name == name; }))
      return dem::Status::error(dem::StatusCode::invalid_parameter,
                                "--only: '" + name +
                                    "' is not a case (REF, ROT+, ROT-, LOAD+, LOAD-, PS+, PS-, CoR+, CoR-, "
                                    "ST+, ST-, CoF+, CoF-)");
  std::stable_sort(plan.begin(), plan.end(), [](const Planned& a, const Planned& b) { return a.cost < b.cost; });
  for (const Planned& p : plan) {
    std::ostringstream line;
    line.precision(3);
    line << "sweep: " << p.c.name << " costs " << p.cost << " x REF";
    progress(line.str());
  }
  // the ranks (mpirun): each case to the rank with the least cost so far (cheapest first, so the
  // shares even out); the tables are the root's once every rank is through (a shared file system)
  dem_tools::Ranks& ranks = dem_tools::Ranks::world();
  std::vector<double> load(static_cast<std::size_t>(ranks.size()), 0.0);
  std::vector<int> owner;
  for (const Planned& p : plan) {
    const auto least = std::min_element(load.begin(), load.end()) - load.begin();
    owner.push_back(static_cast<int>(least));
    load[static_cast<std::size_t>(least)] += p.cost;
  }
  dem::Status mine = dem::Status::success();
  bool finished = true;
  const std::string who = dem_tools::rank_prefix();
  for (std::size_t i = 0; i < plan.size() && mine.ok() && finished; ++i) {
    Planned& p = plan[i];
    if (owner[i] != ranks.rank()) continue;
    if (fs::exists(p.config.out_dir + "/summary.json")) {
      std::ifstream f(p.config.out_dir + "/summary.json");
      std::stringstream text;
      text << f.rdbuf();
      if (text.str().find("\"torus_shape\"") != std::string::npos) {
        progress("sweep: " + p.c.name + " is finished, kept");
        continue;
      }
      // a summary of an earlier version (its rates over other bins, the wall's as printed): not mixed in
      progress("sweep: " + p.c.name + "'s summary.json is of an earlier version (no torus_shape): run again");
      fs::remove(p.config.out_dir + "/summary.json");
      fs::remove(p.config.out_dir + "/restart.bin");
    }
    if (fs::exists(p.config.out_dir + "/restart.bin")) {
      p.config.restart_from = p.config.out_dir + "/restart.bin";
      progress("sweep: " + p.c.name + " continues from its restart");
    }
    progress(who + "sweep: running " + p.c.name);
    auto r = run(p.config, [&](const std::string& line) { progress(who + line); });
    if (!r)
      mine = r.status();
    else if (!r->finished)
      finished = false;  // stopped by stop_after_s: rerun to continue
  }
  const bool every_ok = ranks.all(mine.ok()), every_finished = ranks.all(finished);
  if (!mine.ok()) return mine;
  if (!every_ok)
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              "sweep: another rank's case failed (its message is above)");
  if (!every_finished || !ranks.root()) return dem::Status::success();
  // tables from every case with a summary
  std::map<std::string, std::string> summaries;
  for (const SweepCase& c : table2_cases()) {
    std::ifstream f(out_dir + "/" + c.name + "/summary.json");
    if (f) {
      std::stringstream s;
      s << f.rdbuf();
      summaries[c.name] = s.str();
    }
  }
  const auto& seed = seed_tables();
  const char* quantities[] = {"v_poloidal", "v_toroidal", "Ncp", "Ncf", "Ncw", "Fcp", "Fcf", "Fcw"};
  dem_tools::AtomicFile t3(out_dir + "/table3.csv"), t4(out_dir + "/table4.csv"), dir(out_dir + "/directions.csv");
  t3 << "quantity,case,seed_mean,seed_std,our_mean,our_std,our_standard_error\n";
  t4 << "quantity,case,seed_mean,seed_std,our_mean,our_std,our_standard_error\n";
  dir << "quantity,variation,seed_direction,our_direction,agree\n";
  for (const char* q : quantities) {
    dem_tools::AtomicFile& table = q[0] == 'v' ? t3 : t4;
    double ref_mean = 0, ref_sd = 0;
    const bool have_ref = summaries.count("REF") && our_value(summaries["REF"], q, ref_mean, ref_sd);
    for (const SweepCase& c : table2_cases()) {
      double mean = NAN, sd = NAN;
      const bool ours = summaries.count(c.name) && our_value(summaries[c.name], q, mean, sd);
      const auto s = seed.at(q).find(c.name);
      const bool seeds = s != seed.at(q).end();
      if (!ours && !seeds) continue;
      table << q << "," << c.name << "," << (seeds ? std::to_string(s->second.first) : "") << ","
            << (seeds ? std::to_string(s->second.second) : "") << "," << (ours ? std::to_string(mean) : "") << ","
            << (ours ? std::to_string(sd) : "") << ","
            << (ours ? std::to_string(our_standard_error(summaries[c.name], q)) : "") << "\n";
      if (c.name == "REF" || !seeds || !ours || !have_ref) continue;
      const std::string sd_dir = direction(seed.at(q).at("REF").first, s->second.first);
      const std::string our_dir =
          direction(ref_mean, mean, our_standard_error(summaries["REF"], q), our_standard_error(summaries[c.name], q));
      dir << q << "," << c.name << "," << sd_dir << "," << our_dir << "," << (sd_dir == our_dir ? "yes" : "no") << "\n";
    }
  }
  // the torus's shape per case, and the seed's statements on it
  dem_tools::AtomicFile shapes(out_dir + "/torus_shapes.csv"), statements(out_dir + "/shape_statements.csv");
  shapes << "case,height_at_wall_mm,height_at_wall_se_mm,width_at_plate_mm,width_at_plate_se_mm,torus_area_mm2\n";
  for (const SweepCase& c : table2_cases()) {
    if (!summaries.count(c.name)) continue;
    const std::string& sm = summaries[c.name];
    shapes << c.name << "," << shape_value(sm, "height_at_wall_mm") << "," << shape_value(sm, "height_at_wall_se_mm")
           << "," << shape_value(sm, "width_at_plate_mm") << "," << shape_value(sm, "width_at_plate_se_mm") << ","
           << shape_value(sm, "area_mm2") << "\n";
  }
  statements << "statement,case,quantity,ref_value,case_value,seed_direction,our_direction,held\n";
  for (const ShapeStatement& st : shape_statements()) {
    if (!summaries.count("REF")) break;
    const bool have = summaries.count(st.case_name) > 0;
    const std::string key = std::string(st.quantity) == "H"   ? "height_at_wall"
                            : std::string(st.quantity) == "W" ? "width_at_plate"
                                                              : "area";
    const std::string& ref = summaries["REF"];
    const double a = shape_value(ref, key + (key == "area" ? "_mm2" : "_mm"));
    const double b = have ? shape_value(summaries[st.case_name], key + (key == "area" ? "_mm2" : "_mm")) : NAN;
    // the area has no standard error: the 5 % rule alone
    const double se_a = key == "area" ? -1.0 : shape_value(ref, key + "_se_mm");
    const double se_b = key == "area" || !have ? -1.0 : shape_value(summaries[st.case_name], key + "_se_mm");
    const std::string ours = have && std::isfinite(a) && std::isfinite(b) ? direction(a, b, se_a, se_b) : "";
    statements << "\"" << st.text << "\"," << st.case_name << "," << key << "," << a << ","
               << (have ? std::to_string(b) : "") << "," << st.direction << "," << ours << ","
               << (ours.empty()           ? "not run"
                   : ours == st.direction ? "yes"
                                          : "no")
               << "\n";
  }
  for (const dem_tools::AtomicFile* f : {&t3, &t4, &dir, &shapes, &statements})
    if (dem::Status s = f->commit(); !s.ok()) return s;
  progress("sweep: tables written to " + out_dir);
  return dem::Status::success();
}

}  // namespace spheronizer
