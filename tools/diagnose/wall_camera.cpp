#include "wall_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace diagnose {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double unit_open(std::uint64_t bits) {  // (0, 1)
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

}  // namespace

double standard_normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t h = splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ index);
  const double u1 = unit_open(splitmix64(h)), u2 = unit_open(splitmix64(h ^ 0x5bd1e995ULL));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

double uniform_open(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return unit_open(splitmix64(splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ index) ^ 0x2545f4914f6cdd1dULL));
}

WallCamera::WallCamera(CameraSpec camera, double z_offset, std::uint64_t noise_seed, bool piv_like, bool quarter_copies)
    : cam_(std::move(camera)),
      z_offset_(z_offset),
      seed_(noise_seed),
      piv_like_(piv_like && cam_.has_piv),
      quarter_copies_(quarter_copies) {}

Frame WallCamera::observe(std::uint32_t k, const dem::ParticleView& p) const { return look(k, p, cam_.noise_known); }
Frame WallCamera::observe_exact(std::uint32_t k, const dem::ParticleView& p) const { return look(k, p, false); }

Frame WallCamera::look(std::uint32_t k, const dem::ParticleView& p, bool noisy) const {
  Frame f;
  f.t = cam_.frame_time(k);
  const double from = cam_.sector_from_deg * M_PI / 180.0, width = cam_.sector_rad();
  const double R = cam_.wall_radius;
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  std::vector<Seen> seen;
  std::vector<std::uint64_t> ids;
  for (std::size_t i : order) {
    double x = p.pos_x[i], y = p.pos_y[i], vx = p.vel_x[i], vy = p.vel_y[i];
    for (std::uint64_t q = 0; q < (quarter_copies_ ? 4u : 1u); ++q) {
      if (q > 0) x = -std::exchange(y, x), vx = -std::exchange(vy, vx);  // the next quarter-turn copy
      const double r = std::hypot(x, y);
      if (!(R - r <= cam_.depth_of_view) || r <= 0) break;
      const double theta = std::atan2(y, x);
      double rel = std::fmod(theta - from, 2.0 * M_PI);
      if (rel < 0) rel += 2.0 * M_PI;
      if (rel > width) continue;
      const double c = x / r, s = y / r;
      Seen o;
      o.s = R * rel;
      o.z = p.pos_z[i] + z_offset_;
      o.u_theta = -s * vx + c * vy;
      o.u_z = p.vel_z[i];
      o.u_r = c * vx + s * vy;
      o.depth = std::max(0.0, R - r);
      o.radius = p.radius[i];
      const std::uint64_t who = static_cast<std::uint64_t>(p.id[i]) | (q << 30);
      o.track = static_cast<std::int64_t>(who);
      seen.push_back(o);
      ids.push_back(who);
      break;  // a sector of a quarter turn at most holds one copy (two only on its edges)
    }
  }
  auto noise = [&](std::uint64_t who, int component, double u) {
    const double sigma = cam_.noise_abs + cam_.noise_rel * std::abs(u);
    return u + sigma * standard_normal(
                           seed_, (static_cast<std::uint64_t>(k) << 1) | static_cast<std::uint64_t>(component), who);
  };
  if (!piv_like_) {
    if (noisy)
      for (std::size_t j = 0; j < seen.size(); ++j) {
        seen[j].u_theta = noise(ids[j], 0, seen[j].u_theta);
        seen[j].u_z = noise(ids[j], 1, seen[j].u_z);
      }
    f.seen = std::move(seen);
    return f;
  }
  // PIV-like: the seen particles' velocities averaged per interrogation window of the field of view
  const double w = cam_.window;
  const std::size_t ns = static_cast<std::size_t>(std::ceil((cam_.fov_s_hi - cam_.fov_s_lo) / w - 1e-9));
  const std::size_t nz = static_cast<std::size_t>(std::ceil((cam_.fov_z_hi - cam_.fov_z_lo) / w - 1e-9));
  std::vector<double> su(ns * nz, 0.0), sv(ns * nz, 0.0);
  std::vector<std::uint32_t> n(ns * nz, 0);
  for (const Seen& o : seen) {
    const double a = (o.s - cam_.fov_s_lo) / w, b = (o.z - cam_.fov_z_lo) / w;
    if (a < 0 || b < 0) continue;
    const std::size_t i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
    if (i >= ns || j >= nz) continue;
    su[j * ns + i] += o.u_theta;
    sv[j * ns + i] += o.u_z;
    ++n[j * ns + i];
  }
  for (std::size_t j = 0; j < nz; ++j)
    for (std::size_t i = 0; i < ns; ++i) {
      const std::size_t c = j * ns + i;
      if (n[c] == 0) continue;
      Seen o;
      o.s = cam_.fov_s_lo + (static_cast<double>(i) + 0.5) * w;
      o.z = cam_.fov_z_lo + (static_cast<double>(j) + 0.5) * w;
      o.u_theta = su[c] / n[c];
      o.u_z = sv[c] / n[c];
      if (noisy) {
        o.u_theta = noise(c, 0, o.u_theta);
        o.u_z = noise(c, 1, o.u_z);
      }
      f.seen.push_back(o);
    }
  return f;
}

}  // namespace diagnose
