// The wall-camera observation operator on synthetic particles with known positions and speeds.
#include <cmath>
#include <random>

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

}  // namespace
}  // namespace spheronizer
