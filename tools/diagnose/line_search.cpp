#include "line_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace diagnose {
namespace {

constexpr double kGolden = 0.381966011250105;  // (3 - sqrt 5) / 2

void sort_points(std::vector<LinePoint>& p) {
  std::sort(p.begin(), p.end(), [](const LinePoint& a, const LinePoint& b) { return a.x < b.x; });
}

std::size_t best_index(const std::vector<LinePoint>& p) {
  std::size_t b = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    if (p[i].y < p[b].y) b = i;
  return b;
}

/// The parabola through three points: its second derivative and its vertex (NaN if degenerate).
std::pair<double, double> parabola(const LinePoint& a, const LinePoint& b, const LinePoint& c) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(a.y) || !std::isfinite(b.y) || !std::isfinite(c.y)) return {nan, nan};
  const double den = (a.x - b.x) * (a.x - c.x) * (b.x - c.x);
  if (den == 0) return {nan, nan};
  const double A = (c.x * (b.y - a.y) + b.x * (a.y - c.y) + a.x * (c.y - b.y)) / den;
  const double B = (c.x * c.x * (a.y - b.y) + b.x * b.x * (c.y - a.y) + a.x * a.x * (b.y - c.y)) / den;
  return {2 * A, A > 0 ? -B / (2 * A) : nan};
}

}  // namespace

dem::Result<LineMinimum> line_minimum(std::vector<LinePoint> known, const LineSearchOptions& o,
                                      const std::function<dem::Result<double>(double)>& f) {
  auto bad = [](const std::string& m) { return dem::Status::error(dem::StatusCode::invalid_parameter, m); };
  if (!(o.low < o.high) || !std::isfinite(o.low) || !std::isfinite(o.high))
    return bad("line search: the bounds must be finite with low < high (got [" + std::to_string(o.low) + ", " +
               std::to_string(o.high) + "])");
  if (o.max_evaluations < 0) return bad("line search: max_evaluations must be >= 0");
  if (known.empty()) return bad("line search: at least one known point is needed");
  for (const LinePoint& p : known)
    if (!(p.x >= o.low && p.x <= o.high) || std::isnan(p.y))
      return bad("line search: a known point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                 ") is outside [low, high] or has no value");
  const double range = o.high - o.low;
  const double tol = o.tolerance > 0 ? o.tolerance : 0.01 * range;
  sort_points(known);
  std::vector<LinePoint> p;  // one point per x (the lower value where two coincide)
  for (const LinePoint& k : known)
    if (!p.empty() && std::abs(k.x - p.back().x) <= 1e-12 * range)
      p.back().y = std::min(p.back().y, k.y);
    else
      p.push_back(k);

  LineMinimum out;
  auto near_existing = [&](double x) {
    for (const LinePoint& q : p)
      if (std::abs(q.x - x) < 0.25 * tol) return true;
    return false;
  };
  while (out.evaluations < o.max_evaluations) {
    sort_points(p);
    const std::size_t n = p.size(), b = best_index(p);
    const double xb = p[b].x;
    double next;
    if (n == 1) {  // a first step of a tenth of the range, towards the wider side
      next = (o.high - xb >= xb - o.low) ? std::min(o.high, xb + 0.1 * range) : std::max(o.low, xb - 0.1 * range);
    } else if (b == 0 || b == n - 1) {  // the best is outermost: step outward, or cut towards the neighbour
      const bool left = b == 0;
      const double gap = left ? p[1].x - xb : xb - p[n - 2].x;
      const double room = left ? xb - o.low : o.high - xb;
      if (room > 0.5 * tol)
        next = left ? std::max(o.low, xb - std::max(2 * gap, tol)) : std::min(o.high, xb + std::max(2 * gap, tol));
      else if (gap < tol)
        break;  // on the bound, bracketed within the tolerance
      else
        next = left ? xb + kGolden * gap : xb - kGolden * gap;
    } else {
      const double lgap = xb - p[b - 1].x, rgap = p[b + 1].x - xb;
      if (lgap + rgap < 2 * tol) break;  // bracketed within the tolerance
      const auto [curv, xv] = parabola(p[b - 1], p[b], p[b + 1]);
      (void)curv;
      // a parabola through a lopsided bracket creeps along its short side: cut the long side instead
      const bool lopsided = std::max(lgap, rgap) > 4 * std::min(lgap, rgap);
      if (!lopsided && std::isfinite(xv) && xv > p[b - 1].x && xv < p[b + 1].x && !near_existing(xv))
        next = xv;
      else
        next = rgap > lgap ? xb + kGolden * rgap : xb - kGolden * lgap;
    }
    next = std::clamp(next, o.low, o.high);
    if (near_existing(next)) break;  // nothing new to learn at this tolerance
    auto y = f(next);
    if (!y) return y.status();
    ++out.evaluations;
    p.push_back({next, std::isnan(*y) ? std::numeric_limits<double>::infinity() : *y});
  }
  sort_points(p);
  const std::size_t b = best_index(p);
  out.x = p[b].x;
  out.y = p[b].y;
  out.curvature = std::numeric_limits<double>::quiet_NaN();
  if (b > 0 && b + 1 < p.size()) {
    const double c = parabola(p[b - 1], p[b], p[b + 1]).first;
    if (c > 0) out.curvature = c;
  }
  out.at_bound = std::abs(out.x - o.low) <= 0.5 * tol || std::abs(o.high - out.x) <= 0.5 * tol;
  out.points = std::move(p);
  return out;
}

}  // namespace diagnose
