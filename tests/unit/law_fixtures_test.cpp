// The law parts' fixtures (tests/fixtures/laws/*.txt, one file per part, in the manner of LAMMPS'
// granular unit-test YAML): a contact's inputs (two spheres or a sphere on the plane z = 0, their
// velocities and spins, the history) and what one law evaluation must give (normal force, force
// and torques, the new history, the rolling torque, the cohesion force), computed by
// tools/law_fixture_oracle.py from the parts' equations apart from the C++. Each case runs on
// every kernel path this CPU has: the law pass and the rolling pass on the contact's row, with the
// history set from the fixture; each output within 1e-11 relative of the oracle's (the hooke
// law's fifth root is Newton's here, math.pow there), and every path's bits equal the reference's.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"
#include "kernel_table.hpp"
#include "world_test_access.hpp"

#ifndef DEM_SOURCE_DIR
#error "DEM_SOURCE_DIR must name the source tree"
#endif

namespace dem::test {
namespace {

using Fields = std::map<std::string, std::string>;

Fields fields_of(std::istringstream& in) {
  Fields f;
  for (std::string kv; in >> kv;) {
    const auto eq = kv.find('=');
    f[kv.substr(0, eq)] = eq == std::string::npos ? "" : kv.substr(eq + 1);
  }
  return f;
}

std::vector<double> numbers(const std::string& s) {
  std::vector<double> v;
  std::stringstream in(s);
  for (std::string x; std::getline(in, x, ',');) v.push_back(std::stod(x));
  return v;
}

Vec3 vec(const std::string& s) {
  const std::vector<double> v = numbers(s);
  return {v.at(0), v.at(1), v.at(2)};
}

struct Body {
  double r;
  Vec3 x, v, w;
};
struct Case {
  std::string kind, name;
  double dt = 0;
  std::vector<Body> bodies;
  Fields history, expect;
};
struct Fixture {
  Fields law;
  std::vector<Case> cases;
};

Fixture read_fixture(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Fixture f;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string head;
    words >> head;
    if (head == "law") {
      f.law = fields_of(words);
    } else if (head == "case") {
      Case c;
      words >> c.kind >> c.name;
      c.dt = std::stod(fields_of(words).at("dt"));
      f.cases.push_back(c);
    } else if (head == "a" || head == "b") {
      const Fields b = fields_of(words);
      f.cases.back().bodies.push_back({std::stod(b.at("r")), vec(b.at("x")), vec(b.at("v")), vec(b.at("w"))});
    } else if (head == "history") {
      f.cases.back().history = fields_of(words);
    } else if (head == "expect") {
      f.cases.back().expect = fields_of(words);
    }
  }
  return f;
}

ContactLaw law_of(const Fields& f) {
  ContactLaw l;
  l.model = f.at("model") == "hooke" ? ContactModel::hooke : ContactModel::walton_braun;
  l.k_load = std::stod(f.at("k_load"));
  l.restitution = std::stod(f.at("restitution"));
  l.friction = std::stod(f.at("friction"));
  l.tangential_stiffness_ratio = std::stod(f.at("tangential_stiffness_ratio"));
  l.normal_damping_ratio = std::stod(f.at("normal_damping_ratio"));
  l.tangential_damping_ratio = std::stod(f.at("tangential_damping_ratio"));
  l.young_modulus = std::stod(f.at("young_modulus"));
  l.characteristic_velocity = std::stod(f.at("characteristic_velocity"));
  const std::string r = f.at("rolling"), c = f.at("cohesion");
  l.rolling = r == "cdt"     ? RollingModel::cdt
              : r == "epsd"  ? RollingModel::epsd
              : r == "epsd2" ? RollingModel::epsd2
                             : RollingModel::none;
  l.rolling_friction = std::stod(f.at("rolling_friction"));
  l.rolling_damping = std::stod(f.at("rolling_damping"));
  l.cohesion = c == "sjkr" ? CohesionModel::sjkr : c == "sjkr2" ? CohesionModel::sjkr2 : CohesionModel::none;
  l.cohesion_energy_density = std::stod(f.at("cohesion_energy_density"));
  l.cohesion_tangential_reduce = f.at("cohesion_tangential_reduce") == "1";
  return l;
}

/// One case's outputs after the law (and rolling) pass of `isa`, in the expect line's names.
std::map<std::string, std::vector<double>> run_case(const Fixture& fx, const Case& c, kernels::Isa isa) {
  WorldConfig cfg;
  cfg.domain_min = {-0.1, -0.1, -0.1};
  cfg.domain_max = {0.1, 0.1, 0.1};
  cfg.gravity = {0, 0, 0};
  cfg.time_step = c.dt;
  cfg.allow_initial_overlaps = true;
  cfg.max_initial_overlap_fraction = 1.0;
  World w = must(World::create(cfg));
  MaterialDef m;
  m.density = std::stod(fx.law.at("density"));
  m.contact = law_of(fx.law);
  const MaterialId id = must(w.add_material(m));
  const bool pair = c.kind == "pair";
  if (!pair) must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, id}));
  for (const Body& b : c.bodies) must(w.add_sphere({b.x, b.r, b.v, b.w, id}));
  must(w.advance_steps(0).status);  // the set-up evaluation: the contact's row exists
  World::Impl& im = detail::WorldTestAccess::impl(w);
  detail::LiveContacts& rows = pair ? im.pair_rows : im.wall_rows;
  if (rows.size() != 1) throw std::runtime_error(c.name + ": not one contact row");
  rows.overlap_max[0] = std::stod(c.history.at("overlap_max"));
  const Vec3 s = vec(c.history.at("spring")), q = vec(c.history.at("rolling"));
  rows.spring_x[0] = s.x, rows.spring_y[0] = s.y, rows.spring_z[0] = s.z;
  rows.rolling_x[0] = q.x, rows.rolling_y[0] = q.y, rows.rolling_z[0] = q.z;
  const kernels::KernelTable* t = kernels::table_for(isa);
  const kernels::LawArgs args{
      im.store.columns(), rows.columns(),      im.law_table.data(), im.walls_now.data(), c.dt, 0, 1,
      im.contact_model,   im.hooke_iterations, im.rolling_model,    im.cohesion_model};
  (pair ? t->pair_law : t->wall_law)(args);
  if (im.rolling_model != kernels::kRolling_none) (pair ? t->pair_rolling : t->wall_rolling)(args);
  return {{"normal_force", {rows.normal_force[0]}},
          {"force_a", {rows.fa_x[0], rows.fa_y[0], rows.fa_z[0]}},
          {"torque_a", {rows.ta_x[0], rows.ta_y[0], rows.ta_z[0]}},
          {"torque_b", {rows.tb_x[0], rows.tb_y[0], rows.tb_z[0]}},
          {"overlap_max", {rows.overlap_max[0]}},
          {"spring", {rows.spring_x[0], rows.spring_y[0], rows.spring_z[0]}},
          {"rolling", {rows.rolling_x[0], rows.rolling_y[0], rows.rolling_z[0]}},
          {"rolling_torque", {rows.rolling_torque_x[0], rows.rolling_torque_y[0], rows.rolling_torque_z[0]}},
          {"cohesion_force", {rows.cohesion_force[0]}}};
}

class LawFixture : public ::testing::TestWithParam<const char*> {};

TEST_P(LawFixture, EveryCaseGivesTheOraclesForceTorqueAndHistoryOnEveryPath) {
  const Fixture fx = read_fixture(std::string(DEM_SOURCE_DIR) + "/tests/fixtures/laws/" + GetParam() + ".txt");
  ASSERT_GE(fx.cases.size(), 10u);
  for (const Case& c : fx.cases) {
    const auto ref = run_case(fx, c, kernels::Isa::reference);
    for (const auto& [name, got] : ref) {
      const std::vector<double> want = numbers(c.expect.at(name));
      ASSERT_EQ(want.size(), got.size()) << name;
      double scale = 0;  // a vector's components are compared at the vector's size
      for (double x : want) scale = std::max(scale, std::abs(x));
      for (std::size_t k = 0; k < want.size(); ++k)
        EXPECT_NEAR(got[k], want[k], 1e-11 * scale + 1e-300)
            << GetParam() << " " << c.kind << " " << c.name << ": " << name << "[" << k << "]";
    }
    for (const kernels::Isa isa : {kernels::Isa::sse2, kernels::Isa::avx2, kernels::Isa::avx512}) {
      if (static_cast<int>(isa) > static_cast<int>(kernels::best_supported_isa())) continue;
      const auto wide = run_case(fx, c, isa);
      for (const auto& [name, got] : wide)
        for (std::size_t k = 0; k < got.size(); ++k)
          EXPECT_EQ(got[k], ref.at(name)[k])
              << kernels::isa_name(isa) << " " << GetParam() << " " << c.name << ": " << name << "[" << k << "]";
    }
  }
}

// LIGGGHTS 3.8's `tangential_reduce` beside LIGGGHTS itself (Debian liggghts, the deck
// bench/peer/laws/in.coh_wall with wall.data, its figures in liggghts_tangential_reduce_summary.txt:
// a sphere r 2 mm, rho 1500, held
// at delta 2e-5 m on the plane z = 0 and dragged at 0.01 m/s, hooke Y 5e6, nu 0.3, e 0.5, mu 0.5,
// v_c 0.1, dt 1e-5; fz and fx once sliding, as LIGGGHTS printed them, 7 digits). Here the sliding
// spring is given as history and the law evaluated once: kn delta = 1.365331e-2 N, and
// fx = -mu F_n (off) or -mu |F_n + F_coh| (on).
TEST(CohesionTangentialReduce, ASphereDraggedOnAPlaneFeelsLiggghtsFriction) {
  struct Row {
    const char* cohesion;
    double k;
    bool reduce;
    double fz, fx;  // LIGGGHTS' [N]
  };
  const Row rows[] = {
      {"none", 0.0, false, 1.365331e-2, -6.826653e-3},  {"sjkr", 1e5, false, -1.135377e-2, -6.826653e-3},
      {"sjkr", 1e5, true, -1.135377e-2, -5.676886e-3},  {"sjkr2", 1e5, false, -1.147943e-2, -6.826653e-3},
      {"sjkr2", 1e5, true, -1.147943e-2, -5.739717e-3}, {"sjkr", 2e4, true, 8.651891e-3, -4.325945e-3},
      {"sjkr2", 2e4, true, 8.626758e-3, -4.313379e-3}};
  for (const Row& row : rows) {
    Fixture fx;
    fx.law = {{"model", "hooke"},
              {"density", "1500"},
              {"k_load", "800"},
              {"restitution", "0.5"},
              {"friction", "0.5"},
              {"tangential_stiffness_ratio", "0.2857142857142857"},
              {"normal_damping_ratio", "0"},
              {"tangential_damping_ratio", "0"},
              {"young_modulus", std::to_string(1.0 / (2 * (1 - 0.09) / 5e6))},
              {"characteristic_velocity", "0.1"},
              {"rolling", "none"},
              {"rolling_friction", "0"},
              {"rolling_damping", "0"},
              {"cohesion", row.cohesion},
              {"cohesion_energy_density", std::to_string(row.k)},
              {"cohesion_tangential_reduce", row.reduce ? "1" : "0"}};
    Case c;
    c.kind = "wall";
    c.name = "dragged";
    c.dt = 1e-5;
    c.bodies = {{0.002, {0, 0, 0.002 - 2e-5}, {0.01, 0, 0}, {0, 0, 0}}};
    c.history = {{"overlap_max", "2e-5"}, {"spring", "1e-4,0,0"}, {"rolling", "0,0,0"}};  // sliding
    const auto got = run_case(fx, c, kernels::Isa::reference);
    const std::string what = std::string(row.cohesion) + " k " + std::to_string(row.k) + (row.reduce ? " on" : " off");
    EXPECT_NEAR(got.at("force_a")[2] / row.fz, 1.0, 1e-6) << what;
    EXPECT_NEAR(got.at("force_a")[0] / row.fx, 1.0, 1e-6) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPart, LawFixture,
                         ::testing::Values("walton_braun", "hooke", "rolling_cdt", "rolling_epsd", "rolling_epsd2",
                                           "rolling_epsd_walton_braun", "cohesion_sjkr", "cohesion_sjkr2",
                                           "cohesion_sjkr_reduce", "cohesion_sjkr2_reduce"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace dem::test
