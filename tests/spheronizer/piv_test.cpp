// The wall-camera observation operator on synthetic particles with known positions and speeds.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "piv.hpp"

namespace spheronizer {
namespace {

struct Synthetic {
  std::vector<std::uint32_t> id;
  std::vector<double> x, y, z, vx, vy, vz, wx, wy, wz, fx, fy, fz, r, m;
  std::vector<std::uint32_t> mat;
  dem::ParticleView view() const { return {id, x, y, z, vx, vy, vz, wx, wy, wz, fx, fy, fz, r, m, mat}; }
  void add(double radius_from_axis, double theta, double height, double v_theta, double v_z, double v_r) {
    const double c = std::cos(theta), s = std::sin(theta);
    id.push_back(static_cast<std::uint32_t>(id.size()));
    x.push_back(radius_from_axis * c);
    y.push_back(radius_from_axis * s);
    z.push_back(height);
    vx.push_back(v_r * c - v_theta * s);
    vy.push_back(v_r * s + v_theta * c);
    vz.push_back(v_z);
    for (auto* col : {&wx, &wy, &wz, &fx, &fy, &fz}) col->push_back(0.0);
    r.push_back(0.002);
    m.push_back(1e-5);
    mat.push_back(0);
  }
};

TEST(PivOperator, SeesTheKnownLayersAndFindsTheKnownModes) {
  Synthetic s;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> fast(1.5, 0.05), slow(0.5, 0.05);
  std::uniform_real_distribution<double> th(-0.2, 0.2);
  const double R = 0.150, rp = 0.002;
  for (int k = 0; k < 4000; ++k) {
    // touching the wall (gap 0.5 mm), high and low: fast; a radial velocity that must not count
    s.add(R - rp - 0.0005, th(rng), 0.02, fast(rng), 0.0, 3.0);
    s.add(R - rp - 0.0005, th(rng), 0.003, fast(rng), 0.0, -3.0);
    // 3 mm in from the wall, low: slow (seen only with delta_r = 4 and 8 mm)
    s.add(R - rp - 0.003, th(rng), 0.003, slow(rng), 0.0, 0.0);
    // 3 mm in, high: never seen (only the first layer above 6 mm)
    s.add(R - rp - 0.003, th(rng), 0.03, 9.0, 0.0, 0.0);
    // outside the camera's sector: never seen
    s.add(R - rp - 0.0005, 2.0, 0.02, 9.0, 0.0, 0.0);
  }
  CameraView cam;
  std::vector<SpeedDistribution> d;
  observe(cam, s.view(), d);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].speeds.size(), 8000u);   // delta_r = 2 mm: the first layer only
  EXPECT_EQ(d[1].speeds.size(), 12000u);  // 4 mm: plus the low second layer
  EXPECT_EQ(d[2].speeds.size(), 12000u);
  for (auto& x : d) finish(x, 0.02, 0.05);
  ASSERT_EQ(d[0].modes.size(), 1u);
  EXPECT_NEAR(d[0].modes[0], 1.5, 0.03);
  ASSERT_EQ(d[1].modes.size(), 2u);
  EXPECT_NEAR(d[1].modes[0], 0.5, 0.03);
  EXPECT_NEAR(d[1].modes[1], 1.5, 0.03);
  double area = 0;
  for (double p : d[1].density) area += p * 0.02;
  EXPECT_NEAR(area, 1.0, 1e-9);
}

// Two frames of particles moving rigidly: the PIV-like camera recovers the speed from the
// displacement, averages velocities within a window (so opposite v_z cancel) and sees only the
// particles visible in both frames.
TEST(PivLikeCamera, RecoversSpeedsFromDisplacementsAndAveragesWithinWindows) {
  const double R = 0.150, rp = 0.002, dt = 5e-4, window = 0.004;
  const double r_wall = R - rp - 0.0005;  // first layer
  auto scene = [&](double t) {
    Synthetic s;
    // group A: 1.2 m/s toroidal, 0.5 m/s up, one particle per window along a row at z = 20 mm
    for (int k = 0; k < 10; ++k) {
      const double th0 = -0.2 + 0.03 * k, vt = 1.2;
      s.add(r_wall, th0 + vt / r_wall * t, 0.020 + 0.5 * t, vt, 0.5, 0.0);
    }
    // group B: pairs in one window each, 0.8 m/s toroidal, +-0.6 m/s vertical: window speed 0.8
    for (int k = 0; k < 10; ++k) {
      const double th0 = -0.2 + 0.03 * k + 0.0001, vt = 0.8;
      s.add(r_wall, th0 + vt / r_wall * t, 0.0412 + 0.6 * t, vt, 0.6, 0.0);
      s.add(r_wall, th0 + vt / r_wall * t, 0.0422 - 0.6 * t, vt, -0.6, 0.0);
    }
    return s;
  };
  CameraView cam;
  cam.delta_r = {0.002};
  PivLikeCamera piv(cam, window);
  std::vector<SpeedDistribution> d;
  const Synthetic s0 = scene(0.0), s1 = scene(dt);
  piv.frame(0.0, s0.view(), d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(d[0].speeds.empty());  // one frame: no displacement yet
  piv.frame(dt, s1.view(), d);
  ASSERT_EQ(d[0].speeds.size(), 20u);  // 10 windows of A, 10 of B
  int a = 0, b = 0;
  for (double v : d[0].speeds) {
    // the arc displacement of a chord-free rotation: exact to the midpoint radius, so 1e-9 relative
    if (std::abs(v - std::hypot(1.2, 0.5)) < 1e-6) ++a;
    if (std::abs(v - 0.8) < 1e-6) ++b;
  }
  EXPECT_EQ(a, 10);
  EXPECT_EQ(b, 10);
}

TEST(MeasuredDistribution, ReadsNormalisesAndNamesTheBadLine) {
  const std::string good = testing::TempDir() + "/measured_good.csv";
  std::ofstream(good) << "velocity [m/s];density\n0;0\n1;2\n2;0\n3;1\n4;0\n";
  auto m = read_measured(good);
  ASSERT_TRUE(m.ok()) << m.status().message;
  double area = 0;
  for (std::size_t i = 1; i < m->speed.size(); ++i)
    area += 0.5 * (m->density[i] + m->density[i - 1]) * (m->speed[i] - m->speed[i - 1]);
  EXPECT_NEAR(area, 1.0, 1e-12);
  ASSERT_EQ(m->modes.size(), 2u);
  EXPECT_EQ(m->modes[0], 1.0);
  EXPECT_EQ(m->modes[1], 3.0);
  struct Bad {
    const char* text;
    const char* message;
  } bad[] = {{"v,p\n0,0\n1,1\n1,2\n", ":4: velocities must increase"},
             {"v,p\n0,0\n1,-1\n2,2\n", ":3: density must be >= 0"},
             {"v,p\n0,0\n1,1\nfast,2\n", ":4: expected two numbers"},
             {"v,p\n0,0\n1,1\n", "needs at least 3 points"},
             {"v,p\n0,0\n1,0\n2,0\n", "zero area"}};
  for (const Bad& x : bad) {
    const std::string path = testing::TempDir() + "/measured_bad.csv";
    std::ofstream(path) << x.text;
    auto r = read_measured(path);
    ASSERT_FALSE(r.ok()) << x.text;
    EXPECT_NE(r.status().message.find(path), std::string::npos) << r.status().message;
    EXPECT_NE(r.status().message.find(x.message), std::string::npos) << r.status().message;
  }
  EXPECT_FALSE(read_measured(testing::TempDir() + "/no_such_file.csv").ok());
}

// Distances between a Gaussian sample and a measured Gaussian: the Wasserstein distance of two
// equal-width Gaussians is their shift; their total variation is 2 Phi(shift / 2 sigma) - 1.
TEST(MeasuredDistribution, DistancesMatchTheAnalyticGaussianFigures) {
  const double sigma = 0.2, mu = 1.5;
  for (double shift : {0.0, 0.1, 0.5}) {
    SpeedDistribution d;
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(mu, sigma);
    for (int k = 0; k < 400000; ++k) d.speeds.push_back(std::max(0.0, g(rng)));
    finish(d, 0.01, 0.02);
    const std::string path = testing::TempDir() + "/measured_gauss.csv";
    {
      std::ofstream f(path);
      f << "velocity_m_s,density\n";
      for (int i = 0; i <= 400; ++i) {
        const double v = 0.01 * i, u = (v - mu - shift) / sigma;
        f << v << "," << std::exp(-0.5 * u * u) << "\n";
      }
    }
    auto m = read_measured(path);
    ASSERT_TRUE(m.ok());
    const DistributionDistance dd = compare(d, *m);
    // kernel smoothing widens ours by sqrt(sigma^2 + h^2): 0.5 % in sigma; sampling ~1e-3
    EXPECT_NEAR(dd.wasserstein, shift, 0.01) << "shift " << shift;
    const double tv = std::erf(shift / (2 * sigma) / std::sqrt(2.0));  // = 2 Phi(x) - 1
    EXPECT_NEAR(dd.total_variation, tv, 0.015) << "shift " << shift;
  }
}

// Where the modes come from: 200 speeds around 0.5 m/s seen at z = 3 mm and 100 around 1.5 m/s at
// z = 30 mm (spread +-0.05 m/s evenly): two modes, each basin holding its own cluster, the low one
// 2/3 of the speeds, all below the 6 mm split, the high one 1/3, all above 20 mm, mean heights 3
// and 30 mm.
TEST(PivCamera, ModeOriginsSplitEachModesSpeedsByHeight) {
  SpeedDistribution d;
  for (int k = 0; k < 200; ++k) d.speeds.push_back(0.45 + 0.1 * k / 199.0), d.speed_heights.push_back(0.003);
  for (int k = 0; k < 100; ++k) d.speeds.push_back(1.45 + 0.1 * k / 99.0), d.speed_heights.push_back(0.030);
  finish(d, 0.01, 0.03);
  ASSERT_EQ(d.modes.size(), 2u);
  const auto o = mode_origins(d, {-INFINITY, 0.006, 0.020, INFINITY});
  ASSERT_EQ(o.size(), 2u);
  EXPECT_NEAR(o[0].mode, 0.5, 0.02);
  EXPECT_NEAR(o[1].mode, 1.5, 0.02);
  EXPECT_GT(o[0].basin_hi, 0.55);
  EXPECT_LT(o[0].basin_hi, 1.45);
  EXPECT_EQ(o[0].speeds, 200u);
  EXPECT_EQ(o[1].speeds, 100u);
  EXPECT_NEAR(o[0].share, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(o[0].band_share[0], 1.0, 1e-12);
  EXPECT_NEAR(o[1].band_share[2], 1.0, 1e-12);
  EXPECT_NEAR(o[0].mean_height, 0.003, 1e-12);
  EXPECT_NEAR(o[1].mean_height, 0.030, 1e-12);
  EXPECT_TRUE(mode_origins(SpeedDistribution{}, {0, 1}).empty());
}

}  // namespace
}  // namespace spheronizer
