// The quarter wedge (WorldConfig::quarter_wedge): a vessel that is the same after a quarter turn
// about z, run as its 90-degree wedge with rotationally periodic sides. The expected values come
// from the whole vessel: a four-fold symmetric start (every pellet and its three exact quarter-turn
// copies) run in the whole vessel must stay the wedge's run turned, pellet by pellet, while pellets
// swirl across the sides with live contacts (their tangential springs turned with them) on a
// turning cross-hatched plate. Also: the same bits at any thread count and across a restart from a
// state, the contact count a quarter of the vessel's, and walls without the symmetry refused.
#include <cmath>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "world_test_access.hpp"
#include "../support/scenes.hpp"

namespace dem::test {
namespace {

Vec3 turned(int k, Vec3 v) {  // k quarter turns about z (exact)
  for (int q = 0; q < (k & 3); ++q) v = {-v.y, v.x, v.z};
  return v;
}

/// Pellets of the quarter x > 0, y >= 0: rings round the axis of a 50 mm cylinder, swirling at
/// `omega` [rad/s] with a random velocity on top.
std::vector<SphereDef> quarter(MaterialId m, double omega, int count) {
  std::vector<SphereDef> out;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int k = 0; k < 12 && static_cast<int>(out.size()) < count; ++k)
    for (int ring = 0; ring < 5 && static_cast<int>(out.size()) < count; ++ring) {
      const double rho = 0.025 + ring * 0.0043, z = 0.0025 + k * 0.0043;
      const int around = static_cast<int>(0.5 * M_PI * rho / 0.0043);
      for (int j = 0; j < around && static_cast<int>(out.size()) < count; ++j) {
        const double a = 0.5 * M_PI * (j + 0.5) / around;
        const double x = rho * std::cos(a), y = rho * std::sin(a);
        out.push_back({{x, y, z}, kRadius, {-omega * y + u(rng), omega * x + u(rng), u(rng)}, {}, m});
      }
    }
  return out;
}

World vessel(bool wedge, int threads, KernelPath path = KernelPath::automatic) {
  WorldConfig cfg;
  cfg.kernel_path = path;
  cfg.domain_min = {-0.06, -0.06, -0.01};
  cfg.domain_max = {0.06, 0.06, 0.11};
  cfg.thread_count = threads;
  cfg.skin = 0.001;
  cfg.quarter_wedge = wedge;
  World w = must(World::create(cfg));
  (void)add_swirl_vessel(w);
  return w;
}

constexpr int kPellets = 400;  // in the quarter

World wedge_run(int threads, KernelPath path = KernelPath::automatic) {
  World w = vessel(true, threads, path);
  for (const SphereDef& s : quarter(MaterialId{0}, 60.0, kPellets)) must(w.add_sphere(s).status());
  return w;
}

World whole_run(int threads) {
  World w = vessel(false, threads);
  for (const SphereDef& s : quarter(MaterialId{0}, 60.0, kPellets))
    for (int k = 0; k < 4; ++k) {  // pellet i's copies: ids 4 i + k
      SphereDef c = s;
      c.position = turned(k, s.position);
      c.velocity = turned(k, s.velocity);
      must(w.add_sphere(c).status());
    }
  return w;
}

Vec3 at(const ParticleView& p, const World& w, std::uint32_t id, bool velocity = false) {
  const auto i = static_cast<std::size_t>(w.index_of(ParticleId{id}));
  return velocity ? Vec3{p.vel_x[i], p.vel_y[i], p.vel_z[i]} : Vec3{p.pos_x[i], p.pos_y[i], p.pos_z[i]};
}
double distance(Vec3 a, Vec3 b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

struct Deviation {
  double wedge_position = 0, wedge_velocity = 0;  ///< wedge vs the whole vessel's nearest copy [m], [m/s]
  double whole_asymmetry = 0;                     ///< the whole vessel's copies against each other [m]
};

Deviation compare(const World& wedge, const World& whole) {
  Deviation d;
  const ParticleView pw = wedge.particles(), pv = whole.particles();
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(kPellets); ++i) {
    const Vec3 x = at(pw, wedge, i), v = at(pw, wedge, i, true);
    double best = INFINITY, best_v = INFINITY;
    for (std::uint32_t k = 0; k < 4; ++k) {
      const double e = distance(x, at(pv, whole, 4 * i + k));
      if (e < best) best = e, best_v = distance(v, at(pv, whole, 4 * i + k, true));
      d.whole_asymmetry = std::max(
          d.whole_asymmetry, distance(turned(static_cast<int>(k), at(pv, whole, 4 * i)), at(pv, whole, 4 * i + k)));
    }
    d.wedge_position = std::max(d.wedge_position, best);
    d.wedge_velocity = std::max(d.wedge_velocity, best_v);
  }
  return d;
}

std::size_t pair_contacts(const World& w) {
  std::size_t n = 0;
  for (const ContactView& c : w.contacts()) n += c.kind == ContactKind::particle_particle ? 1 : 0;
  return n;
}

std::size_t contacts_across(const World::Impl& impl) {  // live pair rows whose partner is an image
  std::size_t n = 0;
  for (std::uint64_t key : impl.pair_rows.key) n += (key & 0xffffffffu) >> World::Impl::kImageShift != 0 ? 1 : 0;
  return n;
}

// 1500 steps (10.5 ms) of 400 pellets swirling at 60 rad/s: each crosses a side about once, many of
// them while touching; the whole vessel's own copies drift apart by rounding alone (~1e-15 m), and
// the wedge must follow the vessel as closely: within 1e-12 m and 1e-9 m/s (a history lost or
// turned wrong at a crossing moves a pellet by ~1e-7 m within a few steps).
TEST(QuarterWedge, TheWedgeIsTheWholeVesselTurned) {
  World wedge = wedge_run(1), whole = whole_run(1);
  World::Impl& impl = detail::WorldTestAccess::impl(wedge);
  std::size_t across = 0, turned_rows = 0;
  for (int round = 1; round <= 6; ++round) {
    for (int k = 0; k < 25; ++k) {
      ASSERT_TRUE(wedge.advance_steps(10).ok());
      across = std::max(across, contacts_across(impl));
    }
    ASSERT_TRUE(whole.advance_steps(250).ok());
    const Deviation d = compare(wedge, whole);
    turned_rows = impl.wedge_turned_rows;
    std::printf(
        "[wedge] step %d: wedge vs vessel %.3g m, %.3g m/s; the vessel's own asymmetry %.3g m; "
        "crossings %llu (contacts turned with them %zu), contacts across the sides up to %zu; pair "
        "contacts %zu vs %zu\n",
        round * 250, d.wedge_position, d.wedge_velocity, d.whole_asymmetry,
        static_cast<unsigned long long>(impl.wedge_crossings), turned_rows, across, pair_contacts(wedge),
        pair_contacts(whole));
    EXPECT_LE(d.wedge_position, 1e-12) << "step " << round * 250;
    EXPECT_LE(d.wedge_velocity, 1e-9) << "step " << round * 250;
    EXPECT_EQ(4 * pair_contacts(wedge), pair_contacts(whole)) << "step " << round * 250;
    EXPECT_EQ(4 * wedge.contacts().size(), whole.contacts().size()) << "step " << round * 250;
  }
  // the run tested what it claims: pellets crossed, some while touching, and contacts across the sides
  EXPECT_GT(impl.wedge_crossings, 100u);
  EXPECT_GT(turned_rows, 20u);
  EXPECT_GT(across, 10u);
  EXPECT_EQ(wedge.particles().size(), static_cast<std::size_t>(kPellets)) << "images are not particles";
  for (const ContactView& c : wedge.contacts()) {
    EXPECT_GE(wedge.index_of(c.a), 0);
    if (c.kind == ContactKind::particle_particle) {
      EXPECT_GE(wedge.index_of(c.b), 0) << "an image named as itself";
    }
  }
}

TEST(QuarterWedge, ThreadCountAndARestartDoNotChangeABit) {
  World one = wedge_run(1);
  ASSERT_TRUE(one.advance_steps(1500).ok());
  const std::uint64_t h = one.state_hash();
  for (int threads : {2, 3}) {
    World w = wedge_run(threads);
    ASSERT_TRUE(w.advance_steps(1500).ok());
    EXPECT_EQ(w.state_hash(), h) << threads << " threads";
  }
  World oracle = wedge_run(2, KernelPath::reference);  // the scalar reference path
  ASSERT_TRUE(oracle.advance_steps(1500).ok());
  EXPECT_EQ(oracle.state_hash(), h) << "the reference path";
  // a state written mid-run (with contacts across the sides and pellets outside the wedge awaiting
  // their fold) and read into a new world continues with the same bits
  World first = wedge_run(2);
  ASSERT_TRUE(first.advance_steps(777).ok());
  std::stringstream state;
  ASSERT_TRUE(first.write_state(state).ok());
  World second = vessel(true, 1);
  const Status read = second.read_state(state);
  ASSERT_TRUE(read.ok()) << read.message;
  ASSERT_TRUE(second.advance_steps(1500 - 777).ok());
  EXPECT_EQ(second.state_hash(), h) << "a continuation from the state";
}

TEST(QuarterWedge, WallsWithoutTheQuarterTurnAreRefused) {
  WorldConfig cfg;
  cfg.quarter_wedge = true;
  World w = must(World::create(cfg));
  const MaterialId m = must(w.add_material({}));
  auto refused = [](const Result<WallId>& r, const std::string& parameter) {
    EXPECT_FALSE(r.ok()) << parameter;
    if (r.ok()) return;
    EXPECT_EQ(r.status().code, StatusCode::invalid_parameter);
    EXPECT_NE(r.status().message.find("'" + parameter), std::string::npos) << r.status().message;
    EXPECT_NE(r.status().message.find("quarter_wedge"), std::string::npos) << r.status().message;
  };
  refused(w.add_plane_wall({{0, 0, 0}, {1, 0, 1}, {}, m}), "plane.normal");
  refused(w.add_cylinder_wall({{0.01, 0, 0}, {0, 0, 1}, 0.05, 0.1, 0.0, m}), "cylinder.base");
  HatchedPlateDef plate;
  plate.center = {0.0, 0.02, 0.0};
  plate.material = m;
  refused(w.add_hatched_plate(plate), "hatched_plate.center");
  const Vec3 v[3] = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}};
  const std::uint32_t t[3] = {0, 1, 2};
  MeshWallDef mesh;
  mesh.vertices = v;
  mesh.vertex_count = 3;
  mesh.triangles = t;
  mesh.triangle_count = 1;
  mesh.material = m;
  refused(w.add_mesh_wall(mesh), "");
  HatchedPlateDef upside_down = plate;
  upside_down.center = {0.0, 0.0, 0.2};
  upside_down.normal = {0.0, 0.0, -1.0};
  refused(w.add_hatched_plate(upside_down), "hatched_plate");
  WorldConfig tilted = cfg;
  tilted.gravity = {1.0, 0.0, -9.81};
  EXPECT_NE(World::create(tilted).status().message.find("config.gravity"), std::string::npos);
  // the same walls centred on the axis are taken
  EXPECT_TRUE(w.add_plane_wall({{0, 0, 0.3}, {0, 0, -1}, {0.0, 0.0, -0.1}, m}).ok());
  EXPECT_TRUE(w.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, 0.05, 0.1, 0.0, m}).ok());
  plate.center = {0.0, 0.0, 0.0};
  EXPECT_TRUE(w.add_hatched_plate(plate).ok());
  const WallId cylinder = must(w.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, 0.06, 0.1, 0.0, m}));
  EXPECT_EQ(w.set_wall_velocity(cylinder, {0.1, 0.0, 0.0}).code, StatusCode::invalid_parameter);
  EXPECT_TRUE(w.set_wall_velocity(cylinder, {0.0, 0.0, 0.1}).ok());
}

TEST(QuarterWedge, AContactWithTheHalfTurnImageAcrossTheAxisIsWarnedOf) {
  WorldConfig cfg;
  cfg.quarter_wedge = true;
  cfg.allow_initial_overlaps = true;  // the pellet overlaps its own quarter-turn images too
  cfg.domain_min = {-0.06, -0.06, -0.01};
  cfg.domain_max = {0.06, 0.06, 0.11};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.density = kDensity;
  mat.contact.k_load = kLoad;
  const MaterialId m = must(w.add_material(mat));
  must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, m}).status());
  must(w.add_sphere({{0.0005, 0.0003, kRadius}, kRadius, {}, {}, m}).status());
  ASSERT_TRUE(w.advance_steps(1).ok());
  bool warned = false;
  for (const std::string& s : w.warnings()) warned = warned || s.find("half-turn image") != std::string::npos;
  EXPECT_TRUE(warned);
}

// A pellet moving towards the axis along the side y = 0 meets its own quarter-turn image across the
// other side: their gap closes by sqrt(2) times its displacement, faster than the skin criterion's
// two-displacement sum (the second largest is 0: one pellet). It starts with that gap 1.1 skins
// wide (not a candidate) and touches after 0.78 mm, before a rebuild the plain criterion would
// call. The whole vessel's four copies (the same start turned) are the expected trajectory.
TEST(QuarterWedge, APelletMeetsItsOwnQuarterTurnImageInTime) {
  auto world = [](bool wedge) {
    WorldConfig cfg;
    cfg.domain_min = {-0.06, -0.06, -0.06};
    cfg.domain_max = {0.06, 0.06, 0.06};
    cfg.gravity = {0, 0, 0};
    cfg.time_step = 1e-5;
    cfg.skin = 0.001;
    cfg.quarter_wedge = wedge;
    World w = must(World::create(cfg));
    MaterialDef mat;
    mat.density = kDensity;
    mat.contact.k_load = kLoad;
    const MaterialId m = must(w.add_material(mat));
    const double rho = (2.0 * kRadius + 1.1 * cfg.skin) / std::sqrt(2.0);
    for (int k = 0; k < (wedge ? 1 : 4); ++k)
      must(w.add_sphere({turned(k, {rho, 0.0, 0.0}), kRadius, turned(k, {-0.05, 0.0, 0.0}), {}, m}).status());
    return w;
  };
  World wedge = world(true), whole = world(false);
  std::size_t touched = 0;
  double worst = 0.0;
  for (int round = 0; round < 25; ++round) {
    ASSERT_TRUE(wedge.advance_steps(100).ok());
    ASSERT_TRUE(whole.advance_steps(100).ok());
    touched += wedge.contacts().size();
    worst = std::max(worst, distance(at(wedge.particles(), wedge, 0), at(whole.particles(), whole, 0)));
  }
  EXPECT_GT(touched, 0u) << "the pellet met its image";
  EXPECT_LE(worst, 1e-12) << "the wedge's pellet against the whole vessel's";
}

TEST(QuarterWedge, AStateWrittenAfterAnEditReadsBack) {
  World w = wedge_run(1);
  ASSERT_TRUE(w.advance_steps(600).ok());
  must(w.add_sphere({{0.03, 0.03, 0.09}, kRadius, {}, {}, MaterialId{0}}).status());  // the images dropped
  std::stringstream state;
  ASSERT_TRUE(w.write_state(state).ok());
  World again = vessel(true, 1);
  const Status s = again.read_state(state);
  EXPECT_TRUE(s.ok()) << s.message;
  // a whole vessel's state is not a wedge's
  World whole = whole_run(1);
  ASSERT_TRUE(whole.advance_steps(10).ok());
  std::stringstream whole_state;
  ASSERT_TRUE(whole.write_state(whole_state).ok());
  World wedge = vessel(true, 1);
  const Status refused = wedge.read_state(whole_state);
  EXPECT_EQ(refused.code, StatusCode::invalid_parameter);
  EXPECT_NE(refused.message.find("outside the quarter wedge"), std::string::npos) << refused.message;
}

TEST(QuarterWedge, IdsStayBelowTwoToTheThirty) {
  WorldConfig cfg;
  cfg.quarter_wedge = true;
  World w = must(World::create(cfg));
  const MaterialId m = must(w.add_material({}));
  detail::WorldTestAccess::impl(w).next_particle_id = World::Impl::kSourceIdMask;  // 2^30 - 1 ids used
  const Status s = w.add_sphere({{0.01, 0.01, 0.01}, 0.001, {}, {}, m}).status();
  EXPECT_EQ(s.code, StatusCode::invalid_state);
  EXPECT_NE(s.message.find("2^30"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace dem::test
