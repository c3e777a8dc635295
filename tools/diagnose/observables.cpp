#include "observables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "piv.hpp"
#include "wall_camera.hpp"

namespace diagnose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double quantile(std::vector<double>& v, double q) {  // v is reordered
  if (v.empty()) return kNaN;
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
  const double a = v[lo];
  if (lo + 1 >= v.size()) return a;
  const double b = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(lo) + 1, v.end());
  return a + (pos - static_cast<double>(lo)) * (b - a);
}

/// Pearson correlation of x[t] and x[t + lag] over the t where both are finite.
double autocorrelation(const std::vector<double>& x, std::size_t lag) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  std::size_t n = 0;
  for (std::size_t t = 0; t + lag < x.size(); ++t) {
    const double a = x[t], b = x[t + lag];
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
    ++n;
  }
  if (n < 3) return kNaN;
  const double dn = static_cast<double>(n);
  const double va = saa / dn - (sa / dn) * (sa / dn), vb = sbb / dn - (sb / dn) * (sb / dn);
  if (!(va > 0 && vb > 0)) return kNaN;
  return (sab / dn - sa * sb / (dn * dn)) / std::sqrt(va * vb);
}

ObservableSet compute(const std::vector<const Frame*>& frames, double frame_interval, const ObservableOptions& o) {
  ObservableSet out;
  out.speed_bin = o.speed_bin;
  const std::size_t nb = o.bands.edges.size() > 1 ? o.bands.edges.size() - 1 : 0;
  const double nf = static_cast<double>(std::max<std::size_t>(frames.size(), 1));
  std::vector<double> count(nb, 0.0);
  std::vector<std::vector<double>> ut(nb), uz(nb);
  std::vector<double> heights, speeds, frame_mean_ut(frames.size(), kNaN), frame_count(frames.size(), 0.0);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    double s = 0;
    for (const Seen& x : frames[f]->seen) {
      heights.push_back(x.z);
      speeds.push_back(std::hypot(x.u_theta, x.u_z));
      s += x.u_theta;
      const auto it = std::upper_bound(o.bands.edges.begin(), o.bands.edges.end(), x.z);
      if (it == o.bands.edges.begin() || it == o.bands.edges.end()) continue;
      const std::size_t k = static_cast<std::size_t>(it - o.bands.edges.begin()) - 1;
      count[k] += 1;
      ut[k].push_back(x.u_theta);
      uz[k].push_back(x.u_z);
    }
    frame_count[f] = static_cast<double>(frames[f]->seen.size());
    if (!frames[f]->seen.empty()) frame_mean_ut[f] = s / frame_count[f];
  }
  auto add = [&](const std::string& name, const std::string& band, const std::string& unit, double v) {
    out.items.push_back({name, band, unit, v});
  };
  auto mean_sd = [&](const std::vector<double>& v, double& m, double& sd) {
    if (v.size() < o.min_samples) {
      m = sd = kNaN;
      return;
    }
    double s = 0, ss = 0;
    for (double x : v) s += x;
    m = s / static_cast<double>(v.size());
    for (double x : v) ss += (x - m) * (x - m);
    sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  };
  for (std::size_t k = 0; k < nb; ++k) {
    const std::string band = o.bands.label(k);
    double m = 0, sd = 0;
    add("seen_per_frame", band, "1/frame", count[k] / nf);
    mean_sd(ut[k], m, sd);
    add("mean_u_theta", band, "m/s", m);
    add("sd_u_theta", band, "m/s", sd);
    mean_sd(uz[k], m, sd);
    add("mean_u_z", band, "m/s", m);
    add("sd_u_z", band, "m/s", sd);
  }
  add("seen_per_frame", "all", "1/frame", static_cast<double>(heights.size()) / nf);
  for (double q : {0.1, 0.5, 0.9}) {
    char name[32];
    std::snprintf(name, sizeof name, "height_q%02d", static_cast<int>(std::lround(100 * q)));
    add(name, "all", "m", heights.size() >= o.min_samples ? quantile(heights, q) : kNaN);
  }
  for (double q : {0.1, 0.25, 0.5, 0.75, 0.9}) {
    char name[32];
    std::snprintf(name, sizeof name, "speed_q%02d", static_cast<int>(std::lround(100 * q)));
    add(name, "all", "m/s", speeds.size() >= o.min_samples ? quantile(speeds, q) : kNaN);
  }
  for (double lag_s : o.correlation_lags_s) {
    const std::size_t lag = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(lag_s / frame_interval)));
    char name[48];
    std::snprintf(name, sizeof name, "acf_u_theta_%gs", lag_s);
    add(name, "all", "-", autocorrelation(frame_mean_ut, lag));
    std::snprintf(name, sizeof name, "acf_seen_%gs", lag_s);
    add(name, "all", "-", autocorrelation(frame_count, lag));
  }
  // the speed distribution and its modes (not scored; reported and drawn)
  if (!speeds.empty()) {
    const double vmax = *std::max_element(speeds.begin(), speeds.end());
    const std::size_t bins = static_cast<std::size_t>(std::ceil(vmax / o.speed_bin)) + 1;
    std::vector<double> hist(bins, 0.0), centre(bins);
    for (double v : speeds) hist[std::min(bins - 1, static_cast<std::size_t>(v / o.speed_bin))] += 1;
    for (std::size_t b = 0; b < bins; ++b) {
      hist[b] /= static_cast<double>(speeds.size()) * o.speed_bin;
      centre[b] = (static_cast<double>(b) + 0.5) * o.speed_bin;
    }
    out.speed_density = hist;
    double m = 0, sd = 0;
    for (double v : speeds) m += v;
    m /= static_cast<double>(speeds.size());
    for (double v : speeds) sd += (v - m) * (v - m);
    sd = std::sqrt(sd / static_cast<double>(std::max<std::size_t>(speeds.size() - 1, 1)));
    const double h = std::max(o.speed_bin, 1.06 * sd * std::pow(static_cast<double>(speeds.size()), -0.2));
    std::vector<double> smooth(bins, 0.0);
    for (std::size_t b = 0; b < bins; ++b)
      for (std::size_t c = 0; c < bins; ++c) {
        const double d = (centre[b] - centre[c]) / h;
        smooth[b] += hist[c] * std::exp(-0.5 * d * d);
      }
    out.speed_modes = spheronizer::modes_of(centre, smooth, 0.1);
  }
  return out;
}

std::vector<const Frame*> pointers(const std::vector<Frame>& frames) {
  std::vector<const Frame*> p;
  p.reserve(frames.size());
  for (const Frame& f : frames) p.push_back(&f);
  return p;
}

}  // namespace

std::string Bands::label(std::size_t k) const {
  char b[64];
  std::snprintf(b, sizeof b, "z %g-%g mm", std::round(1e4 * edges[k]) / 10.0, std::round(1e4 * edges[k + 1]) / 10.0);
  return b;
}

Bands default_bands(const CameraSpec& c, double width) {
  const double lo = c.has_piv ? c.fov_z_lo : 0.0, hi = c.has_piv ? c.fov_z_hi : 0.060;
  Bands b;
  const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((hi - lo) / width - 1e-9)));
  for (std::size_t k = 0; k <= n; ++k) b.edges.push_back(std::min(hi, lo + width * static_cast<double>(k)));
  return b;
}

ObservableSet compute_observables(const std::vector<Frame>& frames, double frame_interval, const ObservableOptions& o) {
  return compute(pointers(frames), frame_interval, o);
}

double integrated_correlation_frames(const std::vector<Frame>& frames) {
  std::vector<double> x(frames.size(), kNaN);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    double s = 0;
    for (const Seen& o : frames[f].seen) s += o.u_theta;
    if (!frames[f].seen.empty()) x[f] = s / static_cast<double>(frames[f].seen.size());
  }
  // Sokal's window: sum the autocorrelation until the window reaches 5 times the running estimate
  double tau = 1.0;
  for (std::size_t lag = 1; lag < frames.size() / 4; ++lag) {
    const double r = autocorrelation(x, lag);
    if (!std::isfinite(r)) break;
    tau += 2.0 * r;
    if (static_cast<double>(lag) >= 5.0 * tau) break;
  }
  return std::max(1.0, tau);
}

std::vector<double> bootstrap_sd(const std::vector<Frame>& frames, double frame_interval, const ObservableOptions& o,
                                 std::uint32_t block, std::uint32_t resamples, std::uint64_t seed) {
  const std::vector<const Frame*> all = pointers(frames);
  const std::size_t n = all.size();
  // a block of at most a quarter of the series: longer ones leave the resamples no freedom
  block = std::max<std::uint32_t>(
      1, std::min<std::uint32_t>(block, static_cast<std::uint32_t>(std::max<std::size_t>(n / 4, 1))));
  std::vector<double> sum, sum2;
  std::vector<std::uint32_t> finite;
  for (std::uint32_t r = 0; r < resamples; ++r) {
    std::vector<const Frame*> pick;
    pick.reserve(n);
    for (std::uint64_t k = 0; pick.size() < n; ++k) {
      const double u = uniform_open(seed, r, k);
      const std::size_t start = std::min(n - block, static_cast<std::size_t>(u * static_cast<double>(n - block + 1)));
      for (std::size_t j = 0; j < block && pick.size() < n; ++j) pick.push_back(all[start + j]);
    }
    const ObservableSet s = compute(pick, frame_interval, o);
    if (sum.empty())
      sum.assign(s.items.size(), 0.0), sum2.assign(s.items.size(), 0.0), finite.assign(s.items.size(), 0);
    for (std::size_t i = 0; i < s.items.size() && i < sum.size(); ++i) {
      const double v = s.items[i].value;
      if (!std::isfinite(v)) continue;
      sum[i] += v;
      sum2[i] += v * v;
      ++finite[i];
    }
  }
  // over the resamples where the item could be formed (a sparse band may miss min_samples in a
  // few), if at least 90 % of them could
  std::vector<double> sd(sum.size(), kNaN);
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double R = static_cast<double>(finite[i]);
    if (finite[i] > 1 && R >= 0.9 * static_cast<double>(resamples))
      sd[i] = std::sqrt(std::max(0.0, (sum2[i] - sum[i] * sum[i] / R) / (R - 1)));
  }
  return sd;
}

}  // namespace diagnose
