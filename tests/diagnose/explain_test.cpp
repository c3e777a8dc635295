// Ranking candidates by their signatures (issue 18, part 3), on constructed discrepancies whose
// answer is known: one effect, two effects at once, two effects with the same signature, a step
// beyond the prior range.
#include <gtest/gtest.h>

#include "explain.hpp"

namespace {

using diagnose::Signature;

diagnose::ObservableSet set(const std::vector<double>& v) {
  diagnose::ObservableSet s;
  for (std::size_t i = 0; i < v.size(); ++i)
    s.items.push_back({std::string("o").append(std::to_string(i)), "all", "-", v[i]});
  return s;
}

diagnose::Located located(const std::vector<double>& z) {  // recording - model = z, sigma 1
  diagnose::Located l;
  l.z_threshold = 4;
  for (std::size_t i = 0; i < z.size(); ++i) {
    diagnose::Comparison c;
    c.name = std::string("o").append(std::to_string(i));
    c.band = "all";
    c.recording = 10 + z[i];
    c.model = 10;
    c.sigma = 1;
    c.z = z[i];
    c.differs = std::abs(z[i]) > 4;
    l.rows.push_back(c);
  }
  return l;
}

Signature signature(const std::string& effect, const std::vector<double>& per_unit, double p0 = 1.0, double low = 0,
                    double high = 10) {
  Signature s;
  s.candidate.effect = effect;
  s.candidate.low = low, s.candidate.high = high;
  s.p0 = p0, s.p1 = p0 + 0.5;  // a branch half a unit away
  std::vector<double> base(per_unit.size(), 10.0), moved(per_unit.size());
  for (std::size_t i = 0; i < per_unit.size(); ++i) moved[i] = 10.0 + 0.5 * per_unit[i];
  s.at_p0 = set(base);
  s.at_p1 = set(moved);
  return s;
}

TEST(Explain, OneEffectIsRankedFirstWithItsStep) {
  const std::vector<double> a{3, 2, 0, 0, 1}, b{0, 0, 4, 1, 0}, c{1, -1, 0, 2, 0};
  std::vector<double> z(5);
  for (int i = 0; i < 5; ++i) z[i] = 2.5 * a[i] + (i == 3 ? 0.3 : 0.0);  // a plus a little noise
  const auto e = diagnose::explain(located(z), {signature("B", b), signature("A", a), signature("C", c)});
  ASSERT_EQ(e.ranked.size(), 3u);
  EXPECT_EQ(e.ranked[0].candidate.effect, "A");
  // least squares by hand: a.z = 2.5 |a|^2 = 35, |a|^2 = 14: step 2.5 exactly (a_3 = 0)
  EXPECT_NEAR(e.ranked[0].estimate, 1.0 + 2.5, 1e-12);
  const double dd = 2.5 * 2.5 * 14 + 0.09;
  EXPECT_NEAR(e.ranked[0].explained_fraction, 1 - 0.09 / dd, 1e-12);
  EXPECT_TRUE(e.pairs.empty());  // one effect suffices
}

TEST(Explain, TwoEffectsAtOnceAreReportedAsAPair) {
  const std::vector<double> a{3, 2, 0, 0, 1}, b{0, 0, 4, 1, 0}, c{1, -1, 0, 2, 0};
  std::vector<double> z(5);
  for (int i = 0; i < 5; ++i) z[i] = 2.0 * a[i] + 1.5 * b[i];
  const auto e = diagnose::explain(located(z), {signature("A", a), signature("B", b), signature("C", c)});
  ASSERT_FALSE(e.pairs.empty());
  EXPECT_EQ(e.pairs[0].first, "A");
  EXPECT_EQ(e.pairs[0].second, "B");
  EXPECT_NEAR(e.pairs[0].estimate_first, 3.0, 1e-9);
  EXPECT_NEAR(e.pairs[0].estimate_second, 2.5, 1e-9);
  EXPECT_NEAR(e.pairs[0].explained_fraction, 1.0, 1e-12);
}

TEST(Explain, SameSignatureDirectionsAreReportedTogether) {
  const std::vector<double> a{3, 2, 0, 0, 1}, a2{6.1, 4, 0, 0, 2}, b{0, 0, 4, 1, 0};
  std::vector<double> z(5);
  for (int i = 0; i < 5; ++i) z[i] = 2.0 * a[i];
  const auto e = diagnose::explain(located(z), {signature("A", a), signature("A2", a2), signature("B", b)});
  const auto& top = e.ranked[0];
  ASSERT_TRUE(top.candidate.effect == "A" || top.candidate.effect == "A2");
  ASSERT_EQ(top.indistinguishable_from.size(), 1u);
  EXPECT_EQ(top.indistinguishable_from[0], top.candidate.effect == "A" ? "A2" : "A");
  EXPECT_TRUE(e.ranked[2].indistinguishable_from.empty());  // B
}

TEST(Explain, TheStepStaysInsideThePriorRange) {
  const std::vector<double> a{3, 2, 0, 0, 1};
  std::vector<double> z(5);
  for (int i = 0; i < 5; ++i) z[i] = 4.0 * a[i];  // wants p = 5, the range ends at 2
  const auto e = diagnose::explain(located(z), {signature("A", a, 1.0, 0.0, 2.0)});
  EXPECT_DOUBLE_EQ(e.ranked[0].estimate, 2.0);
  // a step of 1 of the 4 wanted: the residual is (3/4)^2 of the discrepancy
  EXPECT_NEAR(e.ranked[0].explained_fraction, 1 - 0.75 * 0.75, 1e-12);
}

}  // namespace
