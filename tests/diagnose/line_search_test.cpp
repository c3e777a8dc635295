// The fit's bounded line search (issue 18), on functions whose minimum is known in closed form:
// a parabola (found, curvature exact), a minimum on a bound, an asymmetric curve, a noisy parabola,
// the budget of evaluations and the bounds kept, bad input refused.
#include <gtest/gtest.h>

#include <cmath>

#include "line_search.hpp"

namespace {

using diagnose::LinePoint;
using diagnose::LineSearchOptions;

struct Counted {  // a function with its calls recorded
  std::function<double(double)> g;
  std::vector<double> calls;
  dem::Result<double> operator()(double x) {
    calls.push_back(x);
    return g(x);
  }
};

TEST(LineSearch, FindsAParabolasVertexAndItsCurvature) {
  Counted f{[](double x) { return 3.0 * (x - 0.37) * (x - 0.37) + 1.0; }, {}};
  LineSearchOptions o{0.0, 1.0, 8, 0.0};
  auto m = diagnose::line_minimum({{0.8, f.g(0.8)}}, o, std::ref(f));
  ASSERT_TRUE(m.ok()) << m.status().message;
  EXPECT_NEAR(m->x, 0.37, 0.01);  // the tolerance, 1 % of the range
  EXPECT_NEAR(m->y, 1.0, 3 * 0.01 * 0.01);
  EXPECT_NEAR(m->curvature, 6.0, 1e-9);  // y'' = 2 * 3, exact for a parabola
  EXPECT_FALSE(m->at_bound);
  EXPECT_LE(m->evaluations, 8);
  EXPECT_EQ(static_cast<std::size_t>(m->evaluations), f.calls.size());
}

TEST(LineSearch, AMinimumOnABoundIsReachedAndFlagged) {
  Counted f{[](double x) { return 2.0 * x + 0.1; }, {}};
  LineSearchOptions o{0.2, 1.0, 8, 0.0};
  auto m = diagnose::line_minimum({{0.5, f.g(0.5)}}, o, std::ref(f));
  ASSERT_TRUE(m.ok());
  EXPECT_DOUBLE_EQ(m->x, 0.2);
  EXPECT_TRUE(m->at_bound);
  EXPECT_TRUE(std::isnan(m->curvature));
  for (double x : f.calls) EXPECT_TRUE(x >= 0.2 && x <= 1.0) << x;
}

TEST(LineSearch, AnAsymmetricCurveFromAFarStart) {
  // exp(3x) - 6x: minimum where 3 exp(3x) = 6, x = ln(2) / 3
  Counted f{[](double x) { return std::exp(3 * x) - 6 * x; }, {}};
  LineSearchOptions o{0.0, 2.0, 10, 0.0};
  auto m = diagnose::line_minimum({{1.5, f.g(1.5)}}, o, std::ref(f));
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m->x, std::log(2.0) / 3, 0.02);
  // y'' = 9 exp(3x) = 18 at the minimum; the three-point parabola over a bracket a few tolerances wide
  EXPECT_NEAR(m->curvature, 18.0, 0.2 * 18.0);
}

TEST(LineSearch, KnownPointsAreReusedNotEvaluatedAgain) {
  // the baseline, the signature's branch and the estimate already bracket the vertex
  Counted f{[](double x) { return (x - 4000) * (x - 4000) / 1e6; }, {}};
  LineSearchOptions o{0.0, 20000.0, 4, 0.0};
  auto m = diagnose::line_minimum({{0, 16}, {10000, 36}, {3000, 1}}, o, std::ref(f));
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m->x, 4000, 1e-6 * 20000);  // the first parabola through exact points lands on the vertex
  for (double x : f.calls) EXPECT_TRUE(x != 0 && x != 10000 && x != 3000) << x;
  EXPECT_EQ(m->points.size(), 3u + f.calls.size());
}

TEST(LineSearch, AnEstimateBesideTheBaselineStillStepsOutward) {
  // the best known point outermost with a neighbour a tenth of a tolerance away: the outward step
  // is at least one tolerance, so the search goes on and finds the vertex far off
  Counted f{[](double x) { return (x - 0.3) * (x - 0.3); }, {}};
  LineSearchOptions o{0.0, 1.0, 8, 0.0};
  auto m = diagnose::line_minimum({{0.499, f.g(0.499)}, {0.5, f.g(0.5)}, {0.75, f.g(0.75)}}, o, std::ref(f));
  ASSERT_TRUE(m.ok());
  EXPECT_GT(m->evaluations, 0);
  EXPECT_NEAR(m->x, 0.3, 0.01);
}

TEST(LineSearch, ANanValueCountsAsTheWorst) {
  // f has no value left of 0.4 (a run with nothing to compare): those points are never the best
  Counted f{[](double x) { return x < 0.4 ? std::nan("") : (x - 0.5) * (x - 0.5); }, {}};
  LineSearchOptions o{0.0, 1.0, 8, 0.0};
  auto m = diagnose::line_minimum({{0.9, f.g(0.9)}}, o, std::ref(f));
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m->x, 0.5, 0.02);
  EXPECT_TRUE(std::isfinite(m->y));
  for (const auto& p : m->points) EXPECT_FALSE(std::isnan(p.y)) << p.x;
}

TEST(LineSearch, ANoisyParabolaStaysNearItsVertex) {
  // noise of 2 % of the curve's rise over the range: the best point within 10 % of the range
  int k = 0;
  Counted f{[&k](double x) { return (x - 0.6) * (x - 0.6) + 0.02 * 0.36 * std::sin(12.9898 * (++k)); }, {}};
  LineSearchOptions o{0.0, 1.0, 7, 0.0};
  auto m = diagnose::line_minimum({{0.1, f.g(0.1)}}, o, std::ref(f));
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m->x, 0.6, 0.1);
  EXPECT_LE(m->evaluations, 7);
}

TEST(LineSearch, TheBudgetIsKept) {
  Counted f{[](double x) { return std::cos(20 * x); }, {}};
  LineSearchOptions o{0.0, 1.0, 3, 0.0};
  auto m = diagnose::line_minimum({{0.5, f.g(0.5)}}, o, std::ref(f));
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(f.calls.size(), 3u);
  o.max_evaluations = 0;
  f.calls.clear();
  m = diagnose::line_minimum({{0.5, f.g(0.5)}}, o, std::ref(f));
  ASSERT_TRUE(m.ok());
  EXPECT_TRUE(f.calls.empty());
  EXPECT_DOUBLE_EQ(m->x, 0.5);
}

TEST(LineSearch, AFailedEvaluationStopsTheSearchWithItsStatus) {
  auto f = [](double) -> dem::Result<double> {
    return dem::Status::error(dem::StatusCode::invalid_parameter, "simulation lost 3 pellets");
  };
  auto m = diagnose::line_minimum({{0.5, 1.0}}, {0.0, 1.0, 5, 0.0}, f);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message.find("lost 3 pellets"), std::string::npos);
}

TEST(LineSearch, BadInputIsRefusedWithTheReason) {
  auto f = [](double x) -> dem::Result<double> { return x; };
  auto a = diagnose::line_minimum({}, {0.0, 1.0, 5, 0.0}, f);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message.find("known point"), std::string::npos);
  auto b = diagnose::line_minimum({{0.5, 1}}, {1.0, 0.0, 5, 0.0}, f);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message.find("low < high"), std::string::npos);
  auto c = diagnose::line_minimum({{1.5, 1}}, {0.0, 1.0, 5, 0.0}, f);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message.find("outside"), std::string::npos);
}

}  // namespace
