// The fill: a layer the load fills in part is spread over the whole plate (each quadrant holds its
// binomial share), in the whole vessel and the wedge alike.
// A quarter wedge's state (geometry.quarter_wedge): written as the whole vessel it stands for, each
// pellet with its three quarter-turn copies bit for bit; read back into a wedge without losing the
// pellets near its sides (they only are dropped from a state that is not four-fold), into a whole
// vessel as all four copies. Expected values: the wedge's own pellets before writing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <tuple>

#include "liggghts_dump.hpp"
#include "ref_config.hpp"
#include "run.hpp"

namespace spheronizer {
namespace {

Config wedge_case() {
  Config c = test::ref();
  c.load_kg = 0.1;  // 497 pellets in the wedge
  c.plate_rpm = 1500;
  c.quarter_wedge = true;
  c.threads = 1;
  return c;
}

// 100 g: 1989 pellets, about half of the first layer's 3,800 sites
TEST(Fill, APartLayerIsSpreadOverThePlate) {
  for (const bool wedge : {false, true}) {
    Config c = wedge_case();
    c.quarter_wedge = wedge;
    auto built = build_vessel(c);
    ASSERT_TRUE(built.ok()) << built.status().message;
    ASSERT_TRUE(fill(*built, c).ok());
    const dem::ParticleView p = built->world.particles();
    const double n = static_cast<double>(p.size());
    ASSERT_EQ(p.size(), wedge ? 497u : 1989u);
    double sz = 0;
    for (std::size_t i = 0; i < p.size(); ++i) sz += p.pos_z[i];
    EXPECT_NEAR(sz / n, 1.5 * c.pellet_radius, 1e-4);  // all in the first layer
    // the halves x < 0 / x > 0 and y < 0 / y > 0 of the wedge's first quarter (x, y < 75 mm), or of
    // the whole plate: each holds its binomial share within 4 standard deviations
    const double mid = wedge ? 0.075 : 0.0;
    double below_x = 0, below_y = 0, inner = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      below_x += p.pos_x[i] < mid, below_y += p.pos_y[i] < mid;
      inner += std::hypot(p.pos_x[i], p.pos_y[i]) < 0.1035;  // r < R_fill / sqrt(2): half the area
    }
    const double sd = std::sqrt(n * 0.25);
    if (!wedge) {
      EXPECT_NEAR(below_x, 0.5 * n, 4 * sd);
      EXPECT_NEAR(below_y, 0.5 * n, 4 * sd);
    } else {
      EXPECT_GT(below_y, 0.2 * n);  // the rows fill put every one below y = 63 mm (15 rows)
      EXPECT_LT(below_y, 0.8 * n);
    }
    EXPECT_NEAR(inner, 0.5 * n, 4 * sd) << wedge;
  }
}

using Key = std::tuple<double, double, double, double, double, double>;  // x y z vx vy radius

TEST(WedgeState, IsWrittenAsTheWholeVesselAndReadBackWithoutLosingAPellet) {
  const Config c = wedge_case();
  auto built = build_vessel(c);
  ASSERT_TRUE(built.ok()) << built.status().message;
  Vessel v = std::move(built).value();
  ASSERT_TRUE(v.quarter_wedge);
  ASSERT_TRUE(fill(v, c).ok());
  ASSERT_TRUE(v.world.set_wall_angular_velocity(v.plate, c.plate_rpm * 2.0 * M_PI / 60.0).ok());
  ASSERT_TRUE(v.world.advance_steps(30000).ok());  // 0.2 s: the plate turned by an angle that is no quarter turn
  const double angle = *v.world.wall_angle(v.plate);
  ASSERT_GT(std::fmod(std::abs(angle), 0.5 * M_PI), 1e-3);
  const dem::ParticleView p = v.world.particles();
  const std::size_t n = p.size();
  // pellets touching or near the wedge's sides: the state must keep them
  std::size_t near_sides = 0;
  for (std::size_t i = 0; i < n; ++i) near_sides += p.pos_x[i] < p.radius[i] || p.pos_y[i] < p.radius[i];
  ASSERT_GT(near_sides, 5u);

  const std::string path = testing::TempDir() + "/wedge_state.dump";
  ASSERT_TRUE(write_spun_up_state(path, v).ok());
  auto frames = read_liggghts_dump(path);
  ASSERT_TRUE(frames.ok()) << frames.status().message;
  const DumpFrame& f = frames->back();
  ASSERT_EQ(f.atoms.size(), 4 * n);
  // four-fold bit for bit: every atom's quarter turn is an atom
  std::map<Key, int> atoms;
  for (const DumpAtom& a : f.atoms)
    ++atoms[{a.position.x, a.position.y, a.position.z, a.velocity.x, a.velocity.y, a.radius}];
  for (const DumpAtom& a : f.atoms)
    EXPECT_EQ(atoms.count({-a.position.y, a.position.x, a.position.z, -a.velocity.y, a.velocity.x, a.radius}), 1u);
  // each wedge pellet turned back by the plate's angle is one of them (to rounding of the turn)
  const double ca = std::cos(-angle), sa = std::sin(-angle);
  for (std::size_t i = 0; i < n; i += 37) {
    const double x = ca * p.pos_x[i] - sa * p.pos_y[i], y = sa * p.pos_x[i] + ca * p.pos_y[i];
    EXPECT_EQ(atoms.count({x, y, p.pos_z[i], ca * p.vel_x[i] - sa * p.vel_y[i], sa * p.vel_x[i] + ca * p.vel_y[i],
                           p.radius[i]}),
              1u)
        << i;
  }

  // into a wedge: the quarter x > 0, y >= 0 of the four copies, every pellet, no warning
  Config again = wedge_case();
  again.initial_state = path;
  auto w2 = build_vessel(again);
  ASSERT_TRUE(w2.ok());
  std::string warned;
  ASSERT_TRUE(load_initial_state(*w2, again, [&](const std::string& m) { warned += m; }).ok());
  EXPECT_EQ(w2->world.particles().size(), n);
  EXPECT_EQ(warned.find("left out"), std::string::npos) << warned;
  const dem::ParticleView q = w2->world.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_TRUE(q.pos_x[i] > 0.0 && q.pos_y[i] >= 0.0) << i;
    EXPECT_EQ(atoms.count({q.pos_x[i], q.pos_y[i], q.pos_z[i], q.vel_x[i], q.vel_y[i], q.radius[i]}), 1u) << i;
  }
  // it runs on
  ASSERT_TRUE(w2->world.advance_steps(50).ok());

  // into the whole vessel: all four copies
  Config whole = again;
  whole.quarter_wedge = false;
  auto w3 = build_vessel(whole);
  ASSERT_TRUE(w3.ok());
  ASSERT_TRUE(load_initial_state(*w3, whole, [](const std::string&) {}).ok());
  EXPECT_EQ(w3->world.particles().size(), 4 * n);

  // a state that is not four-fold (one copy moved by 1e-9 m): the wedge leaves the near-side pellets out
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t atoms_at = text.find("ITEM: ATOMS");
  const std::size_t line = text.find('\n', text.find('\n', atoms_at) + 1) + 1;  // the second atom's line
  const std::size_t x_at = text.find(' ', line) + 1, x_end = text.find(' ', x_at);
  const double x = std::stod(text.substr(x_at, x_end - x_at));
  char moved[40];
  std::snprintf(moved, sizeof moved, "%.17g", x + 1e-9);
  text.replace(x_at, x_end - x_at, moved);
  const std::string broken = testing::TempDir() + "/wedge_state_broken.dump";
  std::ofstream(broken) << text;
  Config from_broken = wedge_case();
  from_broken.initial_state = broken;
  auto w4 = build_vessel(from_broken);
  ASSERT_TRUE(w4.ok());
  warned.clear();
  ASSERT_TRUE(load_initial_state(*w4, from_broken, [&](const std::string& m) { warned += m; }).ok());
  EXPECT_LT(w4->world.particles().size(), n);
  EXPECT_NE(warned.find("left out"), std::string::npos) << warned;
}

}  // namespace
}  // namespace spheronizer
