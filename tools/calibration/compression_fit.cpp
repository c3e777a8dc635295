#include "compression_fit.hpp"

#include <algorithm>
#include <cmath>

namespace calibration {
namespace {

struct Line {
  double slope = 0, intercept = 0, r2 = 0;
  std::size_t n = 0;
};
/// Least squares F = intercept + slope * d over the samples of [a, b] whose force lies in [lo, hi].
Line fit_line(const CompressionCurve& c, std::size_t a, std::size_t b, double lo, double hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  Line l;
  for (std::size_t i = a; i <= b && i < c.force.size(); ++i) {
    const double f = c.force[i];
    if (f < lo || f > hi) continue;
    const double x = c.displacement[i];
    sx += x, sy += f, sxx += x * x, sxy += x * f, syy += f * f;
    ++l.n;
  }
  if (l.n < 3) return l;
  const double n = static_cast<double>(l.n);
  const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
  if (!(vx > 0)) return l;
  l.slope = cxy / vx;
  l.intercept = (sy - l.slope * sx) / n;
  l.r2 = vy > 0 ? cxy * cxy / (vx * vy) : 1.0;
  return l;
}

double trapezoid(const CompressionCurve& c, std::size_t a, std::size_t b) {
  double w = 0;
  for (std::size_t i = a + 1; i <= b; ++i)
    w += 0.5 * (c.force[i] + c.force[i - 1]) * (c.displacement[i] - c.displacement[i - 1]);
  return w;
}

}  // namespace

dem::Result<PelletFit> fit_pellet(const CompressionCurve& c, const FitSettings& s) {
  auto error = [&](std::size_t i, const std::string& why) {
    const std::size_t line = i < c.line.size() ? c.line[i] : 0;
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              c.source + (line ? ":" + std::to_string(line) : "") + ": " + why);
  };
  const std::size_t n = c.force.size();
  PelletFit f;
  f.source = c.source;
  f.diameter = c.diameter;
  const auto [dmin, dmax] = std::minmax_element(c.displacement.begin(), c.displacement.end());
  const double range = *dmax - *dmin;
  if (!(range > 0)) return error(0, "the displacement does not change");
  const double jitter = s.jitter * range, reversal = s.reversal * range;
  const double force_max = *std::max_element(c.force.begin(), c.force.end());

  // 1. cycles, with hysteresis on the displacement; breakage while loading
  bool loading = true;
  Cycle cur;
  std::size_t arg_ext = 0, first_back = n;  // running extreme, first backward step beyond the jitter
  double peak_f = c.force[0];
  std::size_t peak_i = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double d = c.displacement[i];
    if (loading) {
      if (d >= c.displacement[arg_ext]) {
        if (first_back < n && d > c.displacement[arg_ext] + jitter)
          return error(first_back, "the loading displacement is not monotonic (it goes back by more than " +
                                       std::to_string(1e3 * jitter) + " mm and forward again)");
        arg_ext = i;  // a dwell keeps the last sample at the peak displacement
        first_back = n;
      } else if (d < c.displacement[arg_ext] - jitter && first_back == n) {
        first_back = i;
      }
      if (c.force[i] > peak_f) peak_f = c.force[i], peak_i = i;
      // breakage: the force falls by a fraction of its peak while the platen still advances
      // (not in a dwell: the platen must have moved on since the peak)
      if (!f.broken && peak_f > 0.25 * force_max && c.force[i] < (1.0 - s.breakage_drop) * peak_f &&
          d > c.displacement[peak_i] + 0.5 * jitter && first_back == n) {
        f.broken = true;
        f.breakage_force = peak_f;
        f.breakage_displacement = c.displacement[peak_i];
        cur.load_end = peak_i;
        f.cycles.push_back(cur);
        break;
      }
      if (d < c.displacement[arg_ext] - reversal) {  // an unloading started at the (last) extreme
        // the loading ends where the peak displacement was first reached; a dwell lies between
        std::size_t first_peak = arg_ext;
        while (first_peak > cur.load_begin && c.displacement[first_peak - 1] >= c.displacement[arg_ext] - jitter)
          --first_peak;
        cur.load_end = first_peak;
        cur.unload_begin = arg_ext;
        loading = false;
        first_back = n;
        arg_ext = i;
      }
    } else {
      if (d <= c.displacement[arg_ext]) arg_ext = i;
      if (d > c.displacement[arg_ext] + reversal) {  // reloading: a new cycle
        cur.unload_end = arg_ext;
        f.cycles.push_back(cur);
        cur = Cycle{};
        cur.load_begin = arg_ext;
        loading = true;
        peak_f = c.force[i];
        peak_i = i;
        arg_ext = i;
      }
    }
  }
  if (!f.broken) {
    if (loading) {
      cur.load_end = arg_ext;
      f.cycles.push_back(cur);
    } else {
      cur.unload_end = n - 1;
      f.cycles.push_back(cur);
    }
  }
  const Cycle& first = f.cycles.front();
  f.has_unloading = first.unload_begin > first.load_end || (first.unload_end > first.unload_begin);
  if (!f.has_unloading && !f.broken)
    return error(
        n - 1,
        "no unloading branch: the displacement never decreases after its maximum (and the pellet did not break)");

  // 2. linear loading range of the first (virgin) loading, the toe where it meets F = 0
  double peak = 0;
  for (std::size_t i = first.load_begin; i <= first.load_end; ++i) peak = std::max(peak, c.force[i]);
  const Line load = fit_line(c, first.load_begin, first.load_end, s.loading_lo * peak, s.loading_hi * peak);
  if (load.n < 3 || !(load.slope > 0))
    return error(first.load_end, "no linear loading range (fewer than 3 samples between " +
                                     std::to_string(s.loading_lo) + " and " + std::to_string(s.loading_hi) +
                                     " of the peak force)");
  f.k_load = load.slope;
  f.toe = -load.intercept / load.slope;
  f.loading_r2 = load.r2;
  f.peak_force = peak;
  if (f.broken) {
    f.breakage_displacement -= f.toe;
    if (f.diameter > 0) f.strength = 4.0 * f.breakage_force / (M_PI * f.diameter * f.diameter);
  }

  // 3. the first unloading: K2 from its upper part, delta_0 where it meets F = 0
  if (f.has_unloading) {
    const double f_start = c.force[first.unload_begin];
    f.dwell_relaxation = c.force[first.load_end] - f_start;
    f.overlap_max = c.displacement[first.unload_begin] - f.toe;
    const Line un =
        fit_line(c, first.unload_begin, first.unload_end, s.unloading_lo * f_start, s.unloading_hi * f_start);
    if (un.n < 3 || !(un.slope > 0))
      return error(first.unload_end, "the unloading branch has fewer than 3 samples in its fit range");
    f.k_unload = un.slope;
    f.residual = -un.intercept / un.slope - f.toe;
    f.residual_model = f.overlap_max * (1.0 - f.k_load / f.k_unload);
    f.restitution_stiffness = std::sqrt(f.k_load / f.k_unload);
    // energies: the measured loading area (toe included), the returned area (extrapolated on
    // K2 if the record stops above zero force)
    f.work_load = trapezoid(c, first.load_begin, first.unload_begin);
    std::size_t end = first.unload_begin;
    while (end < first.unload_end && c.force[end + 1] > 0) ++end;
    f.unload_end_force = std::max(0.0, c.force[end]);
    f.work_unload = -trapezoid(c, first.unload_begin, end) + 0.5 * f.unload_end_force * f.unload_end_force / f.k_unload;
    f.restitution_energy = f.work_load > 0 && f.work_unload > 0 ? std::sqrt(f.work_unload / f.work_load) : 0.0;
  } else {
    f.overlap_max = f.breakage_displacement;
  }

  // 4. the test speed: stated, or the median loading speed of the record
  f.test_speed = c.test_speed;
  if (!(f.test_speed > 0) && c.time.size() == n) {
    std::vector<double> v;
    for (std::size_t i = first.load_begin + 1; i <= first.load_end; ++i)
      if (c.time[i] > c.time[i - 1])
        v.push_back((c.displacement[i] - c.displacement[i - 1]) / (c.time[i] - c.time[i - 1]));
    if (!v.empty()) {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      f.test_speed = v[v.size() / 2];
    }
  }
  return f;
}

double fitted_force(const PelletFit& f, double d, bool unloading) {
  if (!unloading || !f.has_unloading) return std::max(0.0, f.k_load * d);
  return std::max(0.0, f.k_unload * (d - f.residual));
}

}  // namespace calibration
