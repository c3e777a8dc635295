#include "piv.hpp"

#include <algorithm>
#include <cmath>

namespace spheronizer {

void observe(const CameraView& cam, const dem::ParticleView& p, std::vector<SpeedDistribution>& out) {
  if (out.size() != cam.delta_r.size()) {
    out.assign(cam.delta_r.size(), {});
    for (std::size_t k = 0; k < out.size(); ++k) out[k].delta_r = cam.delta_r[k];
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.pos_z[i];
    if (z < cam.z_min || z > cam.z_max) continue;
    const double r = std::hypot(p.pos_x[i], p.pos_y[i]);
    const double theta = std::atan2(p.pos_y[i], p.pos_x[i]);
    if (theta < cam.theta_min || theta > cam.theta_max) continue;
    const double gap = cam.wall_radius - (r + p.radius[i]);  // particle surface to wall
    const double c = r > 0 ? p.pos_x[i] / r : 1.0, s = r > 0 ? p.pos_y[i] / r : 0.0;
    const double v_theta = c * p.vel_y[i] - s * p.vel_x[i];
    const double speed = std::hypot(v_theta, p.vel_z[i]);  // the radial component is not seen
    for (std::size_t k = 0; k < out.size(); ++k) {
      const double limit = z > cam.z_split ? cam.first_layer_gap : cam.delta_r[k];
      if (gap < limit) out[k].speeds.push_back(speed);
    }
  }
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
  const double h = bandwidth > 0 ? bandwidth : 1.06 * std::sqrt(var) * std::pow(n, -0.2);  // Silverman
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
  const double top = *std::max_element(d.smooth.begin(), d.smooth.end());
  for (std::size_t b = 1; b + 1 < nbins; ++b)
    if (d.smooth[b] > d.smooth[b - 1] && d.smooth[b] >= d.smooth[b + 1] && d.smooth[b] > min_peak * top)
      d.modes.push_back(d.bin_centre[b]);
}

}  // namespace spheronizer
