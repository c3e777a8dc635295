#include "piv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace spheronizer {
namespace {

/// Calls seen(i, r, theta, k) for every particle i the camera sees in curve k.
template <class F>
void for_each_seen(const CameraView& cam, const dem::ParticleView& p, F&& seen) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.pos_z[i];
    if (z < cam.z_min || z > cam.z_max) continue;
    double theta = std::atan2(p.pos_y[i], p.pos_x[i]);
    if (cam.quarter_copies)  // the copy in the sector, if one is: theta + k pi/2 wrapped to (-pi, pi]
      for (int k = 0; k < 4 && (theta < cam.theta_min || theta > cam.theta_max); ++k) {
        const double t = theta + 0.5 * M_PI;
        theta = t > M_PI ? t - 2.0 * M_PI : t;
      }
    if (theta < cam.theta_min || theta > cam.theta_max) continue;
    const double r = std::hypot(p.pos_x[i], p.pos_y[i]);
    const double gap = cam.wall_radius - (r + p.radius[i]);  // particle surface to wall
    for (std::size_t k = 0; k < cam.delta_r.size(); ++k)
      if (gap < (z > cam.z_split ? cam.first_layer_gap : cam.delta_r[k])) seen(i, r, theta, k);
  }
}

void size_to(const CameraView& cam, std::vector<SpeedDistribution>& out) {
  if (out.size() == cam.delta_r.size()) return;
  out.assign(cam.delta_r.size(), {});
  for (std::size_t k = 0; k < out.size(); ++k) out[k].delta_r = cam.delta_r[k];
}

}  // namespace

SizeMix size_mix(const std::vector<double>& bed, const std::vector<SpeedDistribution>& curves, int bins) {
  SizeMix m;
  if (bed.empty()) return m;
  const double lo = *std::min_element(bed.begin(), bed.end()), hi = *std::max_element(bed.begin(), bed.end());
  if (!(hi > lo)) bins = 1;
  for (int b = 0; b < bins; ++b) {
    m.lo.push_back(lo + (hi - lo) * b / bins);
    m.hi.push_back(b + 1 == bins ? hi : lo + (hi - lo) * (b + 1) / bins);
  }
  auto fractions = [&](const std::vector<double>& radii, double& mean) {
    std::vector<double> f(static_cast<std::size_t>(bins), 0.0);
    mean = 0;
    for (double r : radii) {
      const int b = hi > lo ? std::min(bins - 1, static_cast<int>((r - lo) / (hi - lo) * bins)) : 0;
      f[static_cast<std::size_t>(std::max(0, b))] += 1.0;
      mean += r;
    }
    for (double& x : f) x /= std::max<std::size_t>(1, radii.size());
    mean /= std::max<std::size_t>(1, radii.size());
    return f;
  };
  m.bed = fractions(bed, m.bed_mean);
  for (const SpeedDistribution& d : curves) {
    double mean = 0;
    m.seen.push_back(fractions(d.radii, mean));
    m.seen_mean.push_back(mean);
  }
  return m;
}

void observe(const CameraView& cam, const dem::ParticleView& p, std::vector<SpeedDistribution>& out) {
  size_to(cam, out);
  for_each_seen(cam, p, [&](std::size_t i, double r, double, std::size_t k) {
    const double c = r > 0 ? p.pos_x[i] / r : 1.0, s = r > 0 ? p.pos_y[i] / r : 0.0;
    const double v_theta = c * p.vel_y[i] - s * p.vel_x[i];    // the same for every quarter-turn copy
    out[k].speeds.push_back(std::hypot(v_theta, p.vel_z[i]));  // the radial component is not seen
    out[k].speed_heights.push_back(p.pos_z[i]);
    out[k].radii.push_back(p.radius[i]);
    out[k].heights.push_back(p.pos_z[i]);
  });
}

PivLikeCamera::PivLikeCamera(CameraView cam, double window) : cam_(std::move(cam)), window_(window) {}

void PivLikeCamera::frame(double time, const dem::ParticleView& p, std::vector<SpeedDistribution>& out) {
  size_to(cam_, out);
  std::vector<std::vector<Seen>> now(cam_.delta_r.size());
  for_each_seen(cam_, p, [&](std::size_t i, double r, double theta, std::size_t k) {
    now[k].push_back({p.id[i], r, theta, p.pos_z[i]});
    out[k].radii.push_back(p.radius[i]);  // the size mix: every particle seen in a frame
    out[k].heights.push_back(p.pos_z[i]);
  });
  for (auto& list : now) std::sort(list.begin(), list.end(), [](const Seen& a, const Seen& b) { return a.id < b.id; });
  const double interval = time - last_time_;
  if (have_last_ && interval > 0) {
    const double s_min = cam_.wall_radius * cam_.theta_min;
    for (std::size_t k = 0; k < now.size(); ++k) {
      // interrogation windows by (arc, height) index: velocity sums and counts, in a sorted map so
      // that the order of the samples is fixed
      std::map<std::pair<long, long>, std::array<double, 3>> windows;
      auto a = last_[k].begin();
      for (const Seen& b : now[k]) {
        while (a != last_[k].end() && a->id < b.id) ++a;
        if (a == last_[k].end() || a->id != b.id) continue;
        const double r_mid = 0.5 * (a->r + b.r);
        const double v_arc = r_mid * (b.theta - a->theta) / interval, v_z = (b.z - a->z) / interval;
        const double s_mid = cam_.wall_radius * 0.5 * (a->theta + b.theta), z_mid = 0.5 * (a->z + b.z);
        auto& sum = windows[{static_cast<long>(std::floor((s_mid - s_min) / window_)),
                             static_cast<long>(std::floor((z_mid - cam_.z_min) / window_))}];
        sum[0] += v_arc;
        sum[1] += v_z;
        sum[2] += 1.0;
      }
      for (const auto& [key, sum] : windows) {
        out[k].speeds.push_back(std::hypot(sum[0], sum[1]) / sum[2]);
        out[k].speed_heights.push_back(cam_.z_min + (static_cast<double>(key.second) + 0.5) * window_);
      }
    }
  }
  last_ = std::move(now);
  last_time_ = time;
  have_last_ = true;
}

std::vector<double> modes_of(const std::vector<double>& x, const std::vector<double>& y, double min_peak) {
  std::vector<double> modes;
  if (y.size() < 3) return modes;
  const double top = *std::max_element(y.begin(), y.end());
  for (std::size_t b = 1; b + 1 < y.size(); ++b) {
    if (!(y[b] > y[b - 1]) || !(y[b] > min_peak * top)) continue;
    std::size_t e = b;  // a plateau counts once
    while (e + 1 < y.size() && y[e + 1] == y[b]) ++e;
    if (e + 1 < y.size() && y[e + 1] < y[b]) modes.push_back(x[b]);
    b = e;
  }
  return modes;
}

void finish(SpeedDistribution& d, double bin_width, double bandwidth, double min_peak) {
  d.bin_centre.clear();
  d.density.clear();
  d.smooth.clear();
  d.modes.clear();
  if (d.speeds.empty() || !(bin_width > 0)) return;
  const double vmax = *std::max_element(d.speeds.begin(), d.speeds.end());
  const std::size_t nbins = static_cast<std::size_t>(std::ceil((vmax + 1e-12) / bin_width)) + 1;
  std::vector<double> count(nbins, 0.0);
  for (double v : d.speeds) count[std::min(nbins - 1, static_cast<std::size_t>(v / bin_width))] += 1.0;
  const double n = static_cast<double>(d.speeds.size());
  double mean = 0, var = 0;
  for (double v : d.speeds) mean += v / n;
  for (double v : d.speeds) var += (v - mean) * (v - mean) / std::max(1.0, n - 1);
  double h = bandwidth > 0 ? bandwidth : 1.06 * std::sqrt(var) * std::pow(n, -0.2);  // Silverman
  if (!(h > 0)) h = bin_width;                                                       // all speeds equal
  for (std::size_t b = 0; b < nbins; ++b) {
    const double x = (b + 0.5) * bin_width;
    d.bin_centre.push_back(x);
    d.density.push_back(count[b] / (n * bin_width));
    double k = 0;  // Gaussian kernel density at x, from the binned counts
    for (std::size_t q = 0; q < nbins; ++q) {
      if (count[q] == 0) continue;
      const double u = (x - (q + 0.5) * bin_width) / h;
      k += count[q] * std::exp(-0.5 * u * u);
    }
    d.smooth.push_back(k / (n * h * std::sqrt(2 * M_PI)));
  }
  d.modes = modes_of(d.bin_centre, d.smooth, min_peak);
}

dem::Result<MeasuredDistribution> read_measured(const std::string& path) {
  auto error = [&](std::size_t line, const std::string& why) {
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              "measured distribution '" + path + "'" +
                                  (line ? std::string(":").append(std::to_string(line)) : std::string()) + ": " + why);
  };
  std::ifstream in(path);
  if (!in) return error(0, "cannot open");
  MeasuredDistribution m;
  m.source = path;
  std::string line;
  std::size_t number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::replace(line.begin(), line.end(), ';', ',');
    std::replace(line.begin(), line.end(), '\t', ',');
    std::stringstream row(line);
    std::string a, b;
    std::getline(row, a, ',');
    std::getline(row, b, ',');
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double v = std::strtod(a.c_str(), &end_a), p = std::strtod(b.c_str(), &end_b);
    const bool numbers = !a.empty() && !b.empty() && end_a != a.c_str() && end_b != b.c_str() &&
                         std::string(end_a).find_first_not_of(" ") == std::string::npos &&
                         std::string(end_b).find_first_not_of(" ") == std::string::npos;
    if (!numbers) {
      if (!header && m.speed.empty()) {  // the column header (velocity m/s, density)
        header = true;
        continue;
      }
      return error(number, "expected two numbers 'velocity [m/s], density', got '" + line + "'");
    }
    if (!std::isfinite(v) || v < 0) return error(number, "velocity must be >= 0 m/s");
    if (!std::isfinite(p) || p < 0) return error(number, "density must be >= 0");
    if (!m.speed.empty() && !(v > m.speed.back())) return error(number, "velocities must increase");
    m.speed.push_back(v);
    m.density.push_back(p);
  }
  if (m.speed.size() < 3) return error(0, "needs at least 3 points");
  double area = 0;
  for (std::size_t i = 1; i < m.speed.size(); ++i)
    area += 0.5 * (m.density[i] + m.density[i - 1]) * (m.speed[i] - m.speed[i - 1]);
  if (!(area > 0)) return error(0, "the density has zero area");
  for (double& p : m.density) p /= area;
  m.modes = modes_of(m.speed, m.density);
  return m;
}

DistributionDistance compare(const SpeedDistribution& ours, const MeasuredDistribution& measured) {
  DistributionDistance d;
  if (ours.bin_centre.size() < 2 || measured.speed.size() < 2) return d;
  const double h = ours.bin_centre[1] - ours.bin_centre[0];
  const double v_end = std::max(ours.bin_centre.back(), measured.speed.back()) + h;
  auto measured_at = [&](double v) {
    if (v < measured.speed.front() || v > measured.speed.back()) return 0.0;
    const auto it = std::upper_bound(measured.speed.begin(), measured.speed.end(), v);
    if (it == measured.speed.end()) return measured.density.back();
    const std::size_t j = static_cast<std::size_t>(it - measured.speed.begin());
    const double f = (v - measured.speed[j - 1]) / (measured.speed[j] - measured.speed[j - 1]);
    return measured.density[j - 1] + f * (measured.density[j] - measured.density[j - 1]);
  };
  auto ours_at = [&](double v) {
    const double b = v / h - 0.5;
    if (b < 0) return ours.smooth.front();
    const std::size_t j = static_cast<std::size_t>(b);
    if (j + 1 >= ours.smooth.size()) return j < ours.smooth.size() ? ours.smooth[j] : 0.0;
    return ours.smooth[j] + (b - j) * (ours.smooth[j + 1] - ours.smooth[j]);
  };
  // a fine common grid; both densities renormalised on it
  const std::size_t n = std::max<std::size_t>(1000, static_cast<std::size_t>(v_end / (0.1 * h)));
  const double dv = v_end / n;
  std::vector<double> p(n), q(n);
  double sp = 0, sq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = (i + 0.5) * dv;
    sp += (p[i] = ours_at(v)) * dv;
    sq += (q[i] = measured_at(v)) * dv;
  }
  double cp = 0, cq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = sp > 0 ? p[i] / sp : 0, b = sq > 0 ? q[i] / sq : 0;
    d.total_variation += 0.5 * std::abs(a - b) * dv;
    cp += a * dv;
    cq += b * dv;
    d.wasserstein += std::abs(cp - cq) * dv;
  }
  return d;
}

std::vector<ModeOrigin> mode_origins(const SpeedDistribution& d, const std::vector<double>& edges) {
  std::vector<ModeOrigin> out;
  if (d.modes.empty() || d.smooth.size() != d.bin_centre.size()) return out;
  std::vector<double> modes = d.modes;
  std::sort(modes.begin(), modes.end());
  // the basins' bounds: the smooth density's lowest point between neighbouring modes
  std::vector<double> bounds{-INFINITY};
  for (std::size_t k = 0; k + 1 < modes.size(); ++k) {
    double best = INFINITY, at = 0.5 * (modes[k] + modes[k + 1]);
    for (std::size_t b = 0; b < d.bin_centre.size(); ++b)
      if (d.bin_centre[b] > modes[k] && d.bin_centre[b] < modes[k + 1] && d.smooth[b] < best)
        best = d.smooth[b], at = d.bin_centre[b];
    bounds.push_back(at);
  }
  bounds.push_back(INFINITY);
  const std::size_t bands = edges.size() > 1 ? edges.size() - 1 : 0;
  for (std::size_t k = 0; k < modes.size(); ++k) {
    ModeOrigin o;
    o.mode = modes[k];
    o.basin_lo = bounds[k];
    o.basin_hi = bounds[k + 1];
    o.band_share.assign(bands, 0.0);
    double z_sum = 0;
    for (std::size_t i = 0; i < d.speeds.size() && i < d.speed_heights.size(); ++i) {
      const double v = d.speeds[i], z = d.speed_heights[i];
      if (!(v >= o.basin_lo && v < o.basin_hi)) continue;
      ++o.speeds;
      z_sum += z;
      for (std::size_t b = 0; b < bands; ++b)
        if (z >= edges[b] && z < edges[b + 1]) o.band_share[b] += 1.0;
    }
    if (o.speeds > 0) {
      o.mean_height = z_sum / static_cast<double>(o.speeds);
      for (double& x : o.band_share) x /= static_cast<double>(o.speeds);
    }
    o.share = d.speeds.empty() ? 0.0 : static_cast<double>(o.speeds) / static_cast<double>(d.speeds.size());
    out.push_back(o);
  }
  return out;
}

}  // namespace spheronizer
