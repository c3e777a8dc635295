// The model's camera and the observables (issue 18, parts 1-2): placed particles seen or not as
// the geometry says, velocity components by hand, the noise's spread as stated, band statistics,
// quantiles and correlations against hand-made and AR(1) series with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <utility>

#include "locate.hpp"
#include "observables.hpp"
#include "wall_camera.hpp"

namespace {

using diagnose::CameraSpec;
using diagnose::Frame;
using diagnose::Seen;

CameraSpec camera(double from_deg, double to_deg) {
  CameraSpec c;
  c.sector_from_deg = from_deg;
  c.sector_to_deg = to_deg;
  c.wall_radius = 0.150;
  c.depth_of_view = 0.005;
  c.frame_interval = 0.01;
  c.first_frame = 1.0;
  c.frames = 10;
  return c;
}

struct Particles {
  std::vector<std::uint32_t> id;
  std::vector<double> x, y, z, vx, vy, vz, zero, radius;
  void add(std::uint32_t i, double r, double theta_deg, double pz, double u_r, double u_t, double u_z) {
    const double t = theta_deg * M_PI / 180.0;
    id.push_back(i);
    x.push_back(r * std::cos(t));
    y.push_back(r * std::sin(t));
    z.push_back(pz);
    vx.push_back(u_r * std::cos(t) - u_t * std::sin(t));
    vy.push_back(u_r * std::sin(t) + u_t * std::cos(t));
    vz.push_back(u_z);
    zero.push_back(0.0);
    radius.push_back(0.002);
  }
  dem::ParticleView view() const {
    dem::ParticleView v;
    v.id = id, v.pos_x = x, v.pos_y = y, v.pos_z = z, v.vel_x = vx, v.vel_y = vy, v.vel_z = vz;
    v.omega_x = zero, v.omega_y = zero, v.omega_z = zero, v.radius = radius;
    return v;
  }
};

TEST(WallCamera, SeesWhatLiesWithinTheDepthOfViewInsideTheSector) {
  Particles p;
  p.add(5, 0.147, 10.0, 0.010, 0.3, 1.2, -0.4);  // 3 mm from the wall, inside: seen
  p.add(6, 0.140, 10.0, 0.010, 0.0, 1.0, 0.0);   // 10 mm from the wall: not seen
  p.add(7, 0.148, 40.0, 0.010, 0.0, 1.0, 0.0);   // outside the sector
  p.add(3, 0.149, -5.0, 0.002, 0.0, 0.8, 0.1);   // in the wrapped sector below only
  const diagnose::WallCamera cam(camera(0, 30), 0.0015, 1, false);
  const Frame f = cam.observe(2, p.view());
  EXPECT_DOUBLE_EQ(f.t, 1.02);
  ASSERT_EQ(f.seen.size(), 1u);
  const Seen& o = f.seen[0];
  EXPECT_EQ(o.track, 5);
  EXPECT_NEAR(o.s, 0.150 * 10.0 * M_PI / 180.0, 1e-12);  // the arc along the wall, not the centre's
  EXPECT_NEAR(o.z, 0.0115, 1e-15);                       // + the groove depth (z_zero = groove_floor)
  EXPECT_NEAR(o.u_theta, 1.2, 1e-12);
  EXPECT_NEAR(o.u_z, -0.4, 1e-15);
  EXPECT_NEAR(o.u_r, 0.3, 1e-12);
  EXPECT_NEAR(o.depth, 0.003, 1e-12);
  // a sector across the +x axis: [350, 375] holds -5 degrees, 5 degrees along its arc
  const diagnose::WallCamera wrap(camera(350, 375), 0.0, 1, false);
  const Frame g = wrap.observe(0, p.view());
  ASSERT_EQ(g.seen.size(), 2u);  // ids 3 and 5 (at 10 degrees, 20 along), in id order
  EXPECT_EQ(g.seen[0].track, 3);
  EXPECT_NEAR(g.seen[0].s, 0.150 * 5.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(g.seen[1].s, 0.150 * 20.0 * M_PI / 180.0, 1e-12);
}

TEST(WallCamera, NoiseHasTheStatedSpreadAndDependsOnlyOnSeedAndFrame) {
  CameraSpec c = camera(0, 30);
  c.noise_known = true;
  c.noise_abs = 0.02;
  c.noise_rel = 0.1;
  c.frames = 4000;
  Particles p;
  p.add(1, 0.148, 10.0, 0.01, 0.0, 1.5, 0.0);
  const diagnose::WallCamera cam(c, 0.0, 42, false);
  double s = 0, ss = 0, sz = 0, ssz = 0;
  for (std::uint32_t k = 0; k < c.frames; ++k) {
    const Frame f = cam.observe(k, p.view());
    const double e = f.seen[0].u_theta - 1.5, ez = f.seen[0].u_z;
    s += e, ss += e * e, sz += ez, ssz += ez * ez;
  }
  const double n = c.frames;
  // sigma = abs + rel |u|: 0.02 + 0.1 * 1.5 = 0.17 for u_theta, 0.02 for u_z; 4000 draws: the
  // sample sd within 5 % (its own relative error is 1/sqrt(2n) = 1.1 %), the mean within 4 sigma/sqrt(n)
  EXPECT_NEAR(std::sqrt(ss / n - (s / n) * (s / n)), 0.17, 0.05 * 0.17);
  EXPECT_NEAR(std::sqrt(ssz / n - (sz / n) * (sz / n)), 0.02, 0.05 * 0.02);
  EXPECT_NEAR(s / n, 0.0, 4 * 0.17 / std::sqrt(n));
  // the same seed and frame give the same numbers whatever else the camera looked at before
  const diagnose::WallCamera again(c, 0.0, 42, false);
  EXPECT_EQ(again.observe(17, p.view()).seen[0].u_theta, cam.observe(17, p.view()).seen[0].u_theta);
  const diagnose::WallCamera other(c, 0.0, 43, false);
  EXPECT_NE(other.observe(17, p.view()).seen[0].u_theta, cam.observe(17, p.view()).seen[0].u_theta);
  EXPECT_EQ(cam.observe_exact(17, p.view()).seen[0].u_theta,
            p.view().vel_x[0] * -std::sin(M_PI / 18) + p.view().vel_y[0] * std::cos(M_PI / 18));
}

// A quarter wedge's pellets seen through their quarter-turn copies give the frame the camera gives
// of the whole vessel those copies make (built here by hand: (x, y) -> (-y, x), ids id | k << 30),
// the noise included; a sector across +x and one inside the second quadrant.
TEST(WallCamera, AQuarterWedgesPelletsAreSeenAsTheWholeVesselTheyStandFor) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-4.0, 94.0), depth(0.0, 0.007), u(-1.0, 1.0);
  Particles wedge, whole;
  for (std::uint32_t i = 0; i < 400; ++i) {
    const double r = 0.150 - 0.002 - depth(rng), t = angle(rng), z = 0.05 * (1 + u(rng));
    wedge.add(i, r, t, z, u(rng), 1.5 + u(rng), u(rng));
  }
  const std::size_t n = wedge.id.size();
  for (std::uint32_t k = 0; k < 4; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      double x = wedge.x[i], y = wedge.y[i], vx = wedge.vx[i], vy = wedge.vy[i];
      for (std::uint32_t q = 0; q < k; ++q) x = -std::exchange(y, x), vx = -std::exchange(vy, vx);
      whole.id.push_back(wedge.id[i] | (k << 30));
      whole.x.push_back(x), whole.y.push_back(y), whole.z.push_back(wedge.z[i]);
      whole.vx.push_back(vx), whole.vy.push_back(vy), whole.vz.push_back(wedge.vz[i]);
      whole.zero.push_back(0.0), whole.radius.push_back(wedge.radius[i]);
    }
  for (auto [from, to] : {std::pair{340.0, 400.0}, std::pair{100.0, 185.0}}) {
    CameraSpec c = camera(from, to);
    c.noise_known = true;
    c.noise_abs = 0.02;
    c.noise_rel = 0.1;
    const diagnose::WallCamera of_wedge(c, 0.0015, 9, false, true), of_whole(c, 0.0015, 9, false);
    Frame a = of_wedge.observe(3, wedge.view()), b = of_whole.observe(3, whole.view());
    auto by_track = [](const Seen& l, const Seen& r) { return l.track < r.track; };
    std::sort(a.seen.begin(), a.seen.end(), by_track);
    std::sort(b.seen.begin(), b.seen.end(), by_track);
    ASSERT_EQ(a.seen.size(), b.seen.size()) << from;
    ASSERT_GT(a.seen.size(), 50u) << from;  // 400 pellets, 7 mm deep, 60-85 of 360 degrees
    for (std::size_t j = 0; j < a.seen.size(); ++j) {
      EXPECT_EQ(a.seen[j].track, b.seen[j].track);
      EXPECT_EQ(a.seen[j].s, b.seen[j].s);
      EXPECT_EQ(a.seen[j].z, b.seen[j].z);
      EXPECT_EQ(a.seen[j].u_theta, b.seen[j].u_theta);
      EXPECT_EQ(a.seen[j].u_z, b.seen[j].u_z);
      EXPECT_EQ(a.seen[j].u_r, b.seen[j].u_r);
      EXPECT_EQ(a.seen[j].depth, b.seen[j].depth);
    }
    // and not the wedge's own pellets alone: without the copies it sees others, or none
    const Frame plain = of_whole.observe(3, wedge.view());
    EXPECT_NE(plain.seen.size(), a.seen.size()) << from;
  }
}

TEST(WallCamera, PivWindowsAverageTheirParticles) {
  CameraSpec c = camera(0, 30);
  c.has_piv = true;
  c.window = 0.004;
  c.fov_s_lo = 0.0, c.fov_s_hi = 0.040, c.fov_z_lo = 0.0, c.fov_z_hi = 0.020;
  Particles p;
  const double deg_per_mm = 1e-3 / 0.150 * 180.0 / M_PI;
  p.add(1, 0.148, 1.0 * deg_per_mm, 0.001, 0.0, 1.0, 0.2);  // s = 1 mm, z = 1 mm: window (0, 0)
  p.add(2, 0.149, 3.0 * deg_per_mm, 0.003, 0.0, 2.0, 0.0);  // s = 3 mm, z = 3 mm: window (0, 0)
  p.add(3, 0.148, 9.0 * deg_per_mm, 0.013, 0.0, 0.5, 0.1);  // window (2, 3)
  const diagnose::WallCamera cam(c, 0.0, 1, true);
  const Frame f = cam.observe(0, p.view());
  ASSERT_EQ(f.seen.size(), 2u);
  EXPECT_NEAR(f.seen[0].s, 0.002, 1e-15);
  EXPECT_NEAR(f.seen[0].z, 0.002, 1e-15);
  EXPECT_NEAR(f.seen[0].u_theta, 1.5, 1e-12);
  EXPECT_NEAR(f.seen[0].u_z, 0.1, 1e-12);
  EXPECT_NEAR(f.seen[1].s, 0.010, 1e-15);
  EXPECT_NEAR(f.seen[1].z, 0.014, 1e-15);
}

diagnose::ObservableOptions options() {
  diagnose::ObservableOptions o;
  o.bands.edges = {0.0, 0.010, 0.020};
  o.min_samples = 2;
  return o;
}

double item(const diagnose::ObservableSet& s, const std::string& name, const std::string& band) {
  for (const auto& i : s.items)
    if (i.name == name && i.band == band) return i.value;
  ADD_FAILURE() << "no " << name << " in " << band;
  return NAN;
}

TEST(Observables, BandStatisticsAndQuantilesByHand) {
  std::vector<Frame> frames(2);
  auto seen = [](double z, double ut, double uz) {
    Seen s;
    s.z = z, s.u_theta = ut, s.u_z = uz;
    return s;
  };
  frames[0].seen = {seen(0.002, 1.0, 0.0), seen(0.004, 2.0, 0.2), seen(0.015, 0.5, -0.1)};
  frames[1].seen = {seen(0.006, 3.0, 0.4), seen(0.030, 9.0, 0.0)};  // z 30 mm: outside the bands, in "all"
  const auto s = diagnose::compute_observables(frames, 0.01, options());
  EXPECT_DOUBLE_EQ(item(s, "seen_per_frame", "z 0-10 mm"), 1.5);
  EXPECT_DOUBLE_EQ(item(s, "seen_per_frame", "z 10-20 mm"), 0.5);
  EXPECT_DOUBLE_EQ(item(s, "seen_per_frame", "all"), 2.5);
  EXPECT_DOUBLE_EQ(item(s, "mean_u_theta", "z 0-10 mm"), 2.0);
  EXPECT_DOUBLE_EQ(item(s, "sd_u_theta", "z 0-10 mm"), 1.0);  // 1, 2, 3
  EXPECT_NEAR(item(s, "mean_u_z", "z 0-10 mm"), 0.2, 1e-15);
  EXPECT_TRUE(std::isnan(item(s, "mean_u_theta", "z 10-20 mm")));  // one sample < min_samples
  // heights 2, 4, 6, 15, 30 mm: the median 6 mm, q10 at 0.4 of the way from 2 to 4 mm
  EXPECT_NEAR(item(s, "height_q50", "all"), 0.006, 1e-15);
  EXPECT_NEAR(item(s, "height_q10", "all"), 0.0028, 1e-15);
  EXPECT_NEAR(item(s, "speed_q50", "all"), std::hypot(2.0, 0.2), 1e-15);
}

std::vector<Frame> ar1_frames(std::size_t n, double phi, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Frame> f(n);
  double x = 0;
  for (std::size_t t = 0; t < n; ++t) {
    x = phi * x + std::sqrt(1 - phi * phi) * sigma * g(rng);
    Seen s;
    s.z = 0.005;
    s.u_theta = 1.0 + x;
    f[t].seen = {s, s};
  }
  return f;
}

TEST(Observables, CorrelationsAndBootstrapOfAnAr1Flow) {
  // AR(1) with phi = 0.8: autocorrelation phi^k, integrated time (1 + phi) / (1 - phi) = 9 frames,
  // standard error of a mean over n frames sigma sqrt(9 / n)
  const double phi = 0.8, sigma = 0.1;
  const std::vector<Frame> f = ar1_frames(20000, phi, sigma, 7);
  diagnose::ObservableOptions o = options();
  o.correlation_lags_s = {0.01, 0.05};  // 1 and 5 frames
  const auto s = diagnose::compute_observables(f, 0.01, o);
  EXPECT_NEAR(item(s, "acf_u_theta_0.01s", "all"), phi, 0.02);
  EXPECT_NEAR(item(s, "acf_u_theta_0.05s", "all"), std::pow(phi, 5), 0.03);
  EXPECT_NEAR(diagnose::integrated_correlation_frames(f), 9.0, 1.5);
  // the bootstrap's sd of the mean against the spread of means of independent series
  const std::size_t n = 2000;
  const std::vector<Frame> one = ar1_frames(n, phi, sigma, 11);
  const std::uint32_t block = static_cast<std::uint32_t>(std::ceil(2 * diagnose::integrated_correlation_frames(one)));
  const auto sd = diagnose::bootstrap_sd(one, 0.01, o, block, 400, 3);  // the diagnosis's block: 2 tau
  std::size_t at = 0;
  while (!(s.items[at].name == "mean_u_theta" && s.items[at].band == "z 0-10 mm")) ++at;
  const double expected = sigma * std::sqrt(9.0 / static_cast<double>(n));  // 0.0067
  EXPECT_NEAR(sd[at], expected, 0.25 * expected);
}

TEST(Locate, FlagsAShiftBeyondTheThresholdAndNothingElse) {
  diagnose::ObservableSet rec, m1, m2;
  rec.items = {{"mean_u_theta", "z 0-5 mm", "m/s", 1.00}, {"sd_u_theta", "z 0-5 mm", "m/s", 0.30}};
  m1.items = {{"mean_u_theta", "z 0-5 mm", "m/s", 1.10}, {"sd_u_theta", "z 0-5 mm", "m/s", 0.301}};
  m2.items = {{"mean_u_theta", "z 0-5 mm", "m/s", 1.12}, {"sd_u_theta", "z 0-5 mm", "m/s", 0.299}};
  const std::vector<double> rec_sd{0.01, 0.002}, sd1{0.01, 0.002}, sd2{0.01, 0.002};
  auto l = diagnose::locate(rec, rec_sd, {m1, m2}, {sd1, sd2}, 4.0);
  ASSERT_TRUE(l.ok()) << l.status().message;
  // mean: model 1.11; replica spread 0.0141 > own 0.01: excess 0.0001; sigma^2 = 1e-4 + 1e-4 + 2e-4 / 2
  const double sigma = std::sqrt(1e-4 + (2e-4 - 1e-4) + 2e-4 / 2);
  EXPECT_NEAR(l->rows[0].sigma, sigma, 1e-12);
  EXPECT_NEAR(l->rows[0].z, -0.11 / sigma, 1e-9);
  EXPECT_TRUE(l->rows[0].differs);
  EXPECT_FALSE(l->rows[1].differs);
  EXPECT_EQ(l->differing(), 1u);
  EXPECT_FALSE(l->clean());
  EXPECT_FALSE(diagnose::locate(rec, rec_sd, {}, {}, 4.0).ok());
  EXPECT_FALSE(diagnose::locate(rec, {0.01}, {m1}, {sd1}, 4.0).ok());
}

}  // namespace
