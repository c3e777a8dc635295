#include "compression_fit.hpp"

#include <algorithm>
#include <cmath>

namespace calibration {
namespace {

struct Line {
  double slope = 0, intercept = 0, r2 = 0;
  std::size_t n = 0;
};
/// Least squares over whole index ranges [a, b] (the samples are chosen by index, not by their
/// own noisy force: choosing by force truncates the noise at the range's ends and flattens the slope).
Line fit_ranges(const CompressionCurve& c, const std::vector<std::pair<std::size_t, std::size_t>>& ranges) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  Line l;
  for (auto [a, b] : ranges)
    for (std::size_t i = a; i <= b && i < c.force.size(); ++i) {
      const double x = c.displacement[i], f = c.force[i];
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

/// The first and the last index of [a, b] whose smoothed force lies in [lo, hi]; {1, 0} if none.
std::pair<std::size_t, std::size_t> index_range(const std::vector<double>& smooth, std::size_t a, std::size_t b,
                                                double lo, double hi) {
  std::size_t first = 1, last = 0;
  for (std::size_t i = a; i <= b && i < smooth.size(); ++i)
    if (smooth[i] >= lo && smooth[i] <= hi) {
      if (first > last) first = i;
      last = i;
    }
  return {first, last};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

double trapezoid(const CompressionCurve& c, std::size_t a, std::size_t b) {
  double w = 0;
  for (std::size_t i = a + 1; i <= b; ++i)
    w += 0.5 * (c.force[i] + c.force[i - 1]) * (c.displacement[i] - c.displacement[i - 1]);
  return w;
}

}  // namespace

NoiseModel estimate_noise(const CompressionCurve& c) {
  // sigma of white noise = 1.4826 MAD(second difference) / sqrt(6); the kinks (turning points,
  // the fall at breakage) are a few outliers the median ignores
  const std::size_t n = c.force.size();
  NoiseModel m;
  if (n < 5) return m;
  const double fmax = *std::max_element(c.force.begin(), c.force.end());
  std::vector<double> all, low, high, f_low, f_high;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double d2 = std::abs(c.force[i + 1] - 2 * c.force[i] + c.force[i - 1]);
    all.push_back(d2);
    if (c.force[i] < 0.2 * fmax) low.push_back(d2), f_low.push_back(std::abs(c.force[i]));
    if (c.force[i] > 0.5 * fmax) high.push_back(d2), f_high.push_back(c.force[i]);
  }
  const double k = 1.4826 / std::sqrt(6.0);
  m.floor = k * median(all);
  if (low.size() >= 32 && high.size() >= 32) {
    const double s_low = k * median(low), s_high = k * median(high);
    const double a = median(f_low), b = median(f_high);
    m.rel = b > a ? std::max(0.0, (s_high - s_low) / (b - a)) : 0.0;
    m.floor = std::max(0.0, s_low - m.rel * a);
  }
  return m;
}

dem::Result<PelletFit> fit_pellet(const CompressionCurve& c, const FitSettings& s) {
  auto error = [&](std::size_t i, const std::string& why) {
    const std::size_t line = i < c.line.size() ? c.line[i] : 0;
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              c.source + (line ? std::string(":") + std::to_string(line) : "") + ": " + why);
  };
  const std::size_t n = c.force.size();
  PelletFit f;
  f.source = c.source;
  f.diameter = c.diameter;
  const auto [dmin, dmax] = std::minmax_element(c.displacement.begin(), c.displacement.end());
  const double range = *dmax - *dmin;
  if (!(range > 0)) return error(0, "the displacement does not change");
  const double jitter = s.jitter * range, reversal = s.reversal * range;

  // 1. cycles, with hysteresis on the displacement; breakage while loading. The peak and the
  // fall are read on a trailing mean of the force (its noise sigma / sqrt(w)): breakage is a fall
  // below the running peak by breakage_drop of it and by breakage_sigmas of the record's noise at
  // that force, lasting breakage_confirm samples while the platen advances. A single dip, the
  // relaxation in a dwell (the platen stands) and an unloading (it goes back) are not.
  f.noise = estimate_noise(c);
  const std::size_t w = std::max<std::size_t>(1, s.smoothing);
  std::vector<double> smooth(n);
  {
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      sum += c.force[i];
      if (i >= w) sum -= c.force[i - w];
      smooth[i] = sum / static_cast<double>(std::min(i + 1, w));
    }
  }
  const double smooth_max = *std::max_element(smooth.begin(), smooth.end());
  auto falls_at = [&](std::size_t i, double peak_f) {
    return smooth[i] < peak_f - std::max(s.breakage_drop * peak_f, s.breakage_sigmas * f.noise.at(peak_f));
  };
  bool loading = true;
  Cycle cur;
  std::size_t arg_ext = 0, first_back = n;  // running extreme, first backward step beyond the jitter
  double peak_f = smooth[0];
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
      if (smooth[i] > peak_f) peak_f = smooth[i], peak_i = i;
      // breakage: the force falls while the platen still advances (it has moved on since the
      // peak, and goes on moving over the confirmation window)
      if (!f.broken && peak_f > 0.25 * smooth_max && falls_at(i, peak_f) && d > c.displacement[peak_i] + 0.5 * jitter &&
          first_back == n) {
        const std::size_t end = std::min(n - 1, i + s.breakage_confirm);
        bool sustained = end > i || i == n - 1;
        for (std::size_t j = i + 1; j <= end && sustained; ++j)
          sustained = falls_at(j, peak_f) && c.displacement[j] > c.displacement[peak_i] + 0.5 * jitter;
        if (sustained && end > i) sustained = c.displacement[end] > d;  // still advancing
        if (sustained) {
          f.broken = true;
          f.breakage_force = peak_f;
          f.breakage_displacement = c.displacement[peak_i];
          cur.load_end = peak_i;
          f.cycles.push_back(cur);
          break;
        }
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
        peak_f = smooth[i];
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

  // 2. K1 and the toe: the virgin loading line, on the first loading and on every later loading
  // past the previous maximum (Walton-Braun: the same line), the toe where it meets F = 0. The
  // line is fitted first on the later loadings' virgin parts and [loading_core, loading_hi] of
  // the first loading's peak; then the range is extended down the first loading, block by block, while the record stays
  // on that line within toe_sigmas of a block's standard error: the toe's curvature (parabolic seating, Hertz-like
  // contact) stays out.
  double peak = 0;
  for (std::size_t i = first.load_begin; i <= first.load_end; ++i) peak = std::max(peak, smooth[i]);
  const double hi = s.loading_hi * peak, floor_lo = s.loading_lo * peak;
  using Range = std::pair<std::size_t, std::size_t>;
  std::vector<Range> later;  // the virgin parts of later loadings
  for (std::size_t k = 1; k < f.cycles.size(); ++k) {
    const Cycle& cy = f.cycles[k];
    double prev_d = c.displacement[0], prev_f = smooth[0];
    for (std::size_t i = 0; i <= cy.load_begin; ++i)
      prev_d = std::max(prev_d, c.displacement[i]), prev_f = std::max(prev_f, smooth[i]);
    double cycle_peak = 0;
    for (std::size_t i = cy.load_begin; i <= cy.load_end; ++i) cycle_peak = std::max(cycle_peak, smooth[i]);
    std::size_t a = cy.load_begin;
    while (a <= cy.load_end && !(c.displacement[a] > prev_d && smooth[a] > 1.05 * prev_f)) ++a;
    const Range r = index_range(smooth, a, cy.load_end, 1.05 * prev_f, s.loading_hi * cycle_peak);
    if (r.first <= r.second && r.second - r.first >= s.toe_block) later.push_back(r);
  }
  const Range top = index_range(smooth, first.load_begin, first.load_end, s.loading_core * peak, hi);
  std::vector<Range> ranges = later;
  if (top.first <= top.second) ranges.push_back(top);
  Line load = fit_ranges(c, ranges);
  // the first loading, walked down from its core
  const Range whole = index_range(smooth, first.load_begin, first.load_end, floor_lo, hi);
  std::size_t from = top.first <= top.second ? top.first : whole.second + 1;
  const std::size_t m = std::max<std::size_t>(4, s.toe_block);
  for (int pass = 0; pass < 2 && load.n >= 3 && load.slope > 0 && whole.first <= whole.second; ++pass) {
    std::size_t lo_i = top.first <= top.second ? top.first : whole.second + 1;
    for (std::size_t b = lo_i; b >= whole.first + m; b -= m) {
      double res = 0, fsum = 0;
      for (std::size_t i = b - m; i < b; ++i) {
        res += c.force[i] - (load.intercept + load.slope * c.displacement[i]);
        fsum += c.force[i];
      }
      res /= static_cast<double>(m), fsum /= static_cast<double>(m);
      if (std::abs(res) > s.toe_sigmas * f.noise.at(fsum) / std::sqrt(static_cast<double>(m))) break;
      lo_i = b - m;
    }
    from = lo_i;
    std::vector<Range> all = later;
    if (from <= whole.second) all.push_back({from, whole.second});
    const Line refit = fit_ranges(c, all);
    if (refit.n < 3 || !(refit.slope > 0)) break;
    load = refit;
  }
  if (load.n < 3 || !(load.slope > 0))
    return error(first.load_end, "no linear loading range (fewer than 3 samples between " +
                                     std::to_string(s.loading_lo) + " and " + std::to_string(s.loading_hi) +
                                     " of the peak force)");
  f.loading_from = from < n ? smooth[from] : 0.0;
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
    const Line un = fit_ranges(c, {index_range(smooth, first.unload_begin, first.unload_end, s.unloading_lo * f_start,
                                               s.unloading_hi * f_start)});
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
