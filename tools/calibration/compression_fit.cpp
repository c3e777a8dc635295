#include "compression_fit.hpp"

#include <algorithm>
#include <array>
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

/// The first loading's shape from first touch x_c (u = x - x_c): a power-law toe u^p joined with
/// its value and slope at the knee u = knee to the line u - knee (1 - 1/p), times K1. p = 2 is a
/// parabolic seating, p = 1.5 Hertz-like; the line meets F = 0 at u = knee (1 - 1/p).
double toe_and_line(double u, double knee, double p) {
  if (u <= 0) return 0;
  if (u >= knee) return u - knee * (1.0 - 1.0 / p);
  return std::pow(u, p) / (p * std::pow(knee, p - 1.0));
}

struct ToeSample {
  double x, f, w;  ///< displacement, force, weight 1 / sigma^2
  bool line;       ///< a later loading's virgin part: on the line whatever the toe
};
struct ToeFit {
  double k = 0, contact = 0, knee = 0, p = 1.5, chi2 = 0;
};
/// For given (contact, knee, p) K1 is linear: weighted least squares in closed form.
ToeFit toe_fit_at(const std::vector<ToeSample>& v, double contact, double knee, double p) {
  ToeFit t{0, contact, knee, p, 0};
  double shh = 0, sfh = 0, sff = 0;
  for (const ToeSample& s : v) {
    const double u = s.x - contact;
    const double h = s.line ? u - knee * (1.0 - 1.0 / p) : toe_and_line(u, knee, p);
    shh += s.w * h * h, sfh += s.w * s.f * h, sff += s.w * s.f * s.f;
  }
  if (!(shh > 0)) return t.chi2 = INFINITY, t;
  t.k = sfh / shh;
  t.chi2 = std::max(0.0, sff - sfh * sfh / shh);
  return t;
}

/// Nelder-Mead over (contact, knee / scale, p), K1 solved inside; knee > 0 and p in [1.05, 4].
ToeFit toe_fit(const std::vector<ToeSample>& v, double contact0, double knee0, double p0, double scale) {
  auto cost = [&](const std::array<double, 3>& q) -> double {
    if (q[1] <= 1e-4 || q[2] < 1.05 || q[2] > 4.0) return INFINITY;
    return toe_fit_at(v, q[0] * scale, q[1] * scale, q[2]).chi2;
  };
  std::array<std::array<double, 3>, 4> x;
  x[0] = {contact0 / scale, knee0 / scale, p0};
  for (int k = 1; k < 4; ++k) {
    x[k] = x[0];
    x[k][k - 1] += k == 3 ? 0.25 : 0.3 * std::max(knee0 / scale, 0.05);
  }
  std::array<double, 4> y;
  for (int k = 0; k < 4; ++k) y[k] = cost(x[k]);
  for (int it = 0; it < 600; ++it) {
    std::array<int, 4> o{0, 1, 2, 3};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return y[a] < y[b]; });
    const int best = o[0], worst = o[3], second = o[2];
    if (it > 50 && std::abs(y[worst] - y[best]) <= 1e-10 * (std::abs(y[best]) + 1e-30)) break;
    std::array<double, 3> c{0, 0, 0};
    for (int k : {o[0], o[1], o[2]})
      for (int d = 0; d < 3; ++d) c[d] += x[k][d] / 3.0;
    auto along = [&](double t) {
      std::array<double, 3> r;
      for (int d = 0; d < 3; ++d) r[d] = c[d] + t * (x[worst][d] - c[d]);
      return r;
    };
    const auto xr = along(-1.0);
    const double yr = cost(xr);
    if (yr < y[best]) {
      const auto xe = along(-2.0);
      const double ye = cost(xe);
      if (ye < yr)
        x[worst] = xe, y[worst] = ye;
      else
        x[worst] = xr, y[worst] = yr;
    } else if (yr < y[second]) {
      x[worst] = xr, y[worst] = yr;
    } else {
      const auto xc = along(yr < y[worst] ? -0.5 : 0.5);
      const double yc = cost(xc);
      if (yc < std::min(yr, y[worst])) {
        x[worst] = xc, y[worst] = yc;
      } else {  // shrink towards the best
        for (int k = 0; k < 4; ++k)
          if (k != best) {
            for (int d = 0; d < 3; ++d) x[k][d] = x[best][d] + 0.5 * (x[k][d] - x[best][d]);
            y[k] = cost(x[k]);
          }
      }
    }
  }
  const int best = static_cast<int>(std::min_element(y.begin(), y.end()) - y.begin());
  if (!std::isfinite(y[best])) return ToeFit{0, 0, 0, 0, INFINITY};
  return toe_fit_at(v, x[best][0] * scale, x[best][1] * scale, x[best][2]);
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
    return dem::Status::error(
        dem::StatusCode::invalid_parameter,
        c.source + (line ? std::string(":").append(std::to_string(line)) : std::string()) + ": " + why);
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
  // the loading's top: a dwell at the peak displacement (its noise can exceed the jitter, so that
  // the cycle's load_end may lie inside it) is not loading; the samples within 3 platen steps of
  // the peak sample, counted back, are left out
  const std::size_t peak_sample = f.has_unloading && first.unload_begin > 0 ? first.unload_begin : first.load_end;
  std::vector<double> steps;
  for (std::size_t i = first.load_begin + 1; i <= first.load_end; ++i)
    if (c.displacement[i] > c.displacement[i - 1] && c.displacement[i] < c.displacement[peak_sample] - 6 * jitter)
      steps.push_back(c.displacement[i] - c.displacement[i - 1]);
  const double step = median(steps);
  std::size_t load_top = std::min(first.load_end, peak_sample);
  while (load_top > first.load_begin && c.displacement[load_top] >= c.displacement[peak_sample] - 3 * step) --load_top;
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
  const Range top = index_range(smooth, first.load_begin, load_top, s.loading_core * peak, hi);
  std::vector<Range> ranges = later;
  if (top.first <= top.second) ranges.push_back(top);
  Line load = fit_ranges(c, ranges);
  // the first loading, walked down from its core
  const Range whole = index_range(smooth, first.load_begin, load_top, floor_lo, hi);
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
  f.k1_line_samples = load.n;
  auto sigma_at = [&](std::size_t i) { return std::max(f.noise.at(smooth[i]), 1e-12); };

  // 2b. the toe and the line in one least-squares fit (toe_and_line: a power-law toe joined with
  // its value and slope to the K1 line, the exponent fitted): the first loading from its start
  // to toe_fit_hi of its peak, weighted by the record's noise, and the later loadings' virgin
  // parts on the line. The line walk above is the start. K1 counts only if the linear part
  // alone (past the fitted knee, and the later virgin parts) pins it to k1_max_line_se: else
  // the record is "toe only" (the toe's shape would carry K1) and is flagged.
  if (s.toe_model) {
    std::vector<ToeSample> v;
    const Range fit1 = index_range(smooth, first.load_begin, load_top, -INFINITY, s.toe_fit_hi * peak);
    for (std::size_t i = fit1.first; i <= fit1.second && fit1.first <= fit1.second; ++i)
      v.push_back({c.displacement[i], c.force[i], 1.0 / (sigma_at(i) * sigma_at(i)), false});
    for (auto [a, b] : later)
      for (std::size_t i = a; i <= b; ++i)
        v.push_back({c.displacement[i], c.force[i], 1.0 / (sigma_at(i) * sigma_at(i)), true});
    const double knee_force = std::max(f.loading_from, 0.05 * peak);
    const double scale = 1.5 * knee_force / load.slope;
    ToeFit best{0, 0, 0, 0, INFINITY};
    for (double p0 : {1.5, 2.0, 3.0}) {
      const double knee0 = p0 * knee_force / load.slope;
      const ToeFit t = toe_fit(v, f.toe - knee0 * (1.0 - 1.0 / p0), knee0, p0, scale);
      if (t.k > 0 && t.chi2 < best.chi2) best = t;
    }
    if (best.k > 0 && std::isfinite(best.chi2) && v.size() > 4) {
      f.k_load = best.k;
      f.toe = best.contact + best.knee * (1.0 - 1.0 / best.p);
      f.toe_contact = best.contact;
      f.toe_knee = best.knee;
      f.toe_exponent = best.p;
      // the linear part alone: a weighted line's slope error, scaled by the fit's reduced chi^2
      double sw = 0, sx = 0, sxx = 0;
      std::size_t nl = 0;
      for (const ToeSample& t : v)
        if (t.line || t.x - best.contact >= best.knee) sw += t.w, sx += t.w * t.x, sxx += t.w * t.x * t.x, ++nl;
      const double chi2_red = best.chi2 / static_cast<double>(v.size() - 4);
      const double vxx = sxx - (sw > 0 ? sx * sx / sw : 0.0);
      f.k1_line_samples = nl;
      f.k1_line_se = nl >= 3 && vxx > 0 ? std::sqrt(std::max(1.0, chi2_red) / vxx) / best.k : INFINITY;
      f.k1_toe_only = !(f.k1_line_se <= s.k1_max_line_se);
    }
  }
  if (f.broken) {
    f.breakage_displacement -= f.toe;
    if (f.diameter > 0) f.strength = 4.0 * f.breakage_force / (M_PI * f.diameter * f.diameter);
  }

  // 3. the first unloading: K2 from its upper part, delta_0 where it meets F = 0
  if (f.has_unloading) {
    // the unloading line through the turning point (a point on both lines, Walton-Braun), so that
    // K2 has one parameter. The turning point: after a dwell (samples within half a sample step
    // of the peak displacement) its mean displacement and the dwell's end force (a line in the
    // sample index over its last samples); else the peak displacement of a platen reversing at
    // constant speed between the last forward sample i and the first backward one,
    // (x_i + x_i+1 + step) / 2, and the loading fit's force there.
    // a dwell: the samples around the peak sample within 3 steps of it (the peak sample is the
    // displacement noise's highest), trimmed to half a step of their median displacement
    std::size_t turn_end = first.unload_begin, back = first.unload_begin, front = first.unload_begin;
    const double x_peak = c.displacement[first.unload_begin];
    while (back < first.unload_end && c.displacement[back] >= x_peak - 3 * step) ++back;
    while (front > first.load_begin && c.displacement[front - 1] >= x_peak - 3 * step) --front;
    bool has_dwell = back >= front + 19;
    double x_dwell = x_peak;
    if (has_dwell) {
      std::vector<double> dwell_x(c.displacement.begin() + static_cast<std::ptrdiff_t>(front + 3),
                                  c.displacement.begin() + static_cast<std::ptrdiff_t>(back - 3));
      x_dwell = median(dwell_x);
      turn_end = back - 1;
      while (turn_end > front && c.displacement[turn_end] < x_dwell - 0.5 * step) --turn_end;
      while (front < turn_end && c.displacement[front] < x_dwell - 0.5 * step) ++front;
      has_dwell = turn_end >= front + 16;
    }
    auto loading_at = [&](double x) {
      return f.toe_exponent > 0 ? f.k_load * toe_and_line(x - f.toe_contact, f.toe_knee, f.toe_exponent)
                                : f.k_load * (x - f.toe);
    };
    double x_turn = c.displacement[turn_end], f_turn = 0;
    if (has_dwell) {
      const std::size_t dwell = turn_end - front + 1;
      double sx = 0;
      for (std::size_t i = front; i <= turn_end; ++i) sx += c.displacement[i];
      x_turn = sx / static_cast<double>(dwell);
      const std::size_t m = std::min<std::size_t>(128, dwell / 2);
      double sw = 0, st = 0, stt = 0, sf = 0, stf = 0;
      for (std::size_t i = turn_end + 1 - m; i <= turn_end; ++i) {
        const double t = static_cast<double>(i) - static_cast<double>(turn_end);
        sw += 1, st += t, stt += t * t, sf += c.force[i], stf += t * c.force[i];
      }
      const double vt = stt - st * st / sw;
      const double slope = vt > 0 ? (stf - st * sf / sw) / vt : 0.0;
      f_turn = (sf - slope * st) / sw;  // at t = 0, the dwell's last sample
      f.dwell_relaxation = loading_at(x_turn) - f_turn;
    } else {
      if (turn_end + 1 <= first.unload_end)
        x_turn = std::clamp(0.5 * (c.displacement[turn_end] + c.displacement[turn_end + 1] + step),
                            c.displacement[turn_end], c.displacement[turn_end] + step);
      f_turn = loading_at(x_turn);
      f.dwell_relaxation = 0;
    }
    f.pivot_force = f_turn;
    std::vector<Range> un_ranges{
        index_range(smooth, turn_end + 1, first.unload_end, s.unloading_lo * f_turn, s.unloading_hi * f_turn)};
    if (s.unloading_with_reloading && f.cycles.size() > 1) {  // the reloading climbs the same line
      const Cycle& next = f.cycles[1];
      std::size_t b = next.load_begin;
      while (b < next.load_end && c.displacement[b + 1] < x_turn) ++b;
      un_ranges.push_back(index_range(smooth, next.load_begin, b, s.unloading_lo * f_turn, s.unloading_hi * f_turn));
    }
    double sxx = 0, sxf = 0;
    std::size_t un_n = 0;
    for (auto [a, b] : un_ranges)
      for (std::size_t i = a; i <= b && a <= b; ++i) {
        const double w = 1.0 / (sigma_at(i) * sigma_at(i)), dx = c.displacement[i] - x_turn;
        sxx += w * dx * dx, sxf += w * dx * (c.force[i] - f_turn), ++un_n;
      }
    if (un_n < 3 || !(sxx > 0) || !(sxf / sxx > 0))
      return error(first.unload_end, "the unloading branch has fewer than 3 samples in its fit range");
    f.k_unload = sxf / sxx;
    f.unloading_samples = un_n;
    f.residual = x_turn - f_turn / f.k_unload - f.toe;
    f.overlap_max = x_turn - f.toe;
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
