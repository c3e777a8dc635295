// A bounded one-dimensional minimum of a noisy, costly function (issue 18, the fit): each
// evaluation is a simulation, so the search reuses the points already known (the baseline, the
// signature's branch, the explanation's estimate) and spends few new ones. Successive parabolas
// through the best point and its neighbours where they bracket it evenly; a step outward (doubling) while the best
// point is the outermost; golden-section cuts of the longer side where the bracket is lopsided or a parabola fails.
#pragma once
#include <functional>
#include <vector>

#include <dem/status.hpp>

namespace diagnose {

struct LinePoint {
  double x = 0, y = 0;
};

struct LineSearchOptions {
  double low = 0, high = 1;  ///< the bounds (the candidate's prior range)
  int max_evaluations = 6;   ///< new evaluations at most
  double tolerance = 0;      ///< stop when the best point's bracket is narrower (0: 1 % of the range)
};

struct LineMinimum {
  double x = 0, y = 0;            ///< the best point evaluated
  std::vector<LinePoint> points;  ///< every point, known and new, sorted by x
  int evaluations = 0;            ///< new ones
  /// the curvature y'' of the parabola through the best point and its neighbours (NaN when the best
  /// point is at the end of the points or the parabola opens downwards)
  double curvature = 0;
  bool at_bound = false;  ///< the best point is on a bound of the range
};

/// The minimum of `f` over [low, high], from the `known` points (at least one, inside the bounds,
/// not NaN; a NaN from `f` counts as +infinity). `f` returns an error status to stop the search
/// (passed on).
dem::Result<LineMinimum> line_minimum(std::vector<LinePoint> known, const LineSearchOptions& o,
                                      const std::function<dem::Result<double>(double)>& f);

}  // namespace diagnose
