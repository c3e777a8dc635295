#include "explain.hpp"

#include <algorithm>
#include <cmath>

namespace diagnose {
namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

Explanation explain(const Located& located, const std::vector<Signature>& signatures, const ExplainOptions& o) {
  Explanation out;
  const std::size_t n = located.rows.size();
  // the observables every side has: the discrepancy's and every signature's
  std::vector<bool> use(n, true);
  for (std::size_t i = 0; i < n; ++i) {
    const Comparison& c = located.rows[i];
    use[i] = std::isfinite(c.z) && c.sigma > 0;
    for (const Signature& s : signatures)
      use[i] = use[i] && i < s.at_p0.items.size() && i < s.at_p1.items.size() &&
               std::isfinite(s.at_p0.items[i].value) && std::isfinite(s.at_p1.items[i].value);
  }
  std::vector<double> d;
  for (std::size_t i = 0; i < n; ++i)
    if (use[i]) d.push_back(located.rows[i].z);
  out.observables = d.size();
  const double dd = dot(d, d);
  if (d.empty() || !(dd > 0)) return out;
  const double nd = static_cast<double>(d.size());
  std::vector<std::vector<double>> sig;  // per unit of each parameter, in sigma
  for (const Signature& s : signatures) {
    std::vector<double> v;
    const double dp = s.p1 - s.p0;
    for (std::size_t i = 0; i < n; ++i)
      if (use[i])
        v.push_back(dp != 0 ? (s.at_p1.items[i].value - s.at_p0.items[i].value) / (dp * located.rows[i].sigma) : 0.0);
    sig.push_back(std::move(v));
  }
  for (std::size_t j = 0; j < signatures.size(); ++j) {
    const Signature& s = signatures[j];
    RankedCandidate r;
    r.candidate = s.candidate;
    const double ss = dot(sig[j], sig[j]);
    double a = ss > 0 ? dot(d, sig[j]) / ss : 0.0;
    r.estimate = std::clamp(s.p0 + a, s.candidate.low, s.candidate.high);
    a = r.estimate - s.p0;
    double rr = 0;
    for (std::size_t i = 0; i < d.size(); ++i) rr += (d[i] - a * sig[j][i]) * (d[i] - a * sig[j][i]);
    r.explained_fraction = 1.0 - rr / dd;
    r.misfit_before = dd / nd;
    r.misfit_after = rr / nd;
    r.signature_norm = std::sqrt(ss) * std::abs(s.p1 - s.p0);
    out.ranked.push_back(r);
  }
  // same directions: cannot be told apart
  for (std::size_t j = 0; j < signatures.size(); ++j)
    for (std::size_t k = 0; k < signatures.size(); ++k) {
      if (j == k) continue;
      const double nj = std::sqrt(dot(sig[j], sig[j])), nk = std::sqrt(dot(sig[k], sig[k]));
      if (nj > 0 && nk > 0 && std::abs(dot(sig[j], sig[k])) / (nj * nk) > o.same_direction)
        out.ranked[j].indistinguishable_from.push_back(signatures[k].candidate.effect);
    }
  std::stable_sort(out.ranked.begin(), out.ranked.end(), [](const RankedCandidate& a, const RankedCandidate& b) {
    return a.explained_fraction > b.explained_fraction;
  });
  const double best_single = out.ranked.empty() ? 0.0 : out.ranked.front().explained_fraction;
  // pairs: 2x2 least squares, each step inside its prior range
  for (std::size_t j = 0; j < signatures.size(); ++j)
    for (std::size_t k = j + 1; k < signatures.size(); ++k) {
      const double a11 = dot(sig[j], sig[j]), a22 = dot(sig[k], sig[k]), a12 = dot(sig[j], sig[k]);
      const double b1 = dot(d, sig[j]), b2 = dot(d, sig[k]);
      const double det = a11 * a22 - a12 * a12;
      if (!(det > 1e-12 * a11 * a22)) continue;
      if (std::abs(a12) / std::sqrt(a11 * a22) > o.same_direction)
        continue;  // cannot be told apart: together, not a pair
      const Signature &sj = signatures[j], &sk = signatures[k];
      const double pj = std::clamp(sj.p0 + (b1 * a22 - b2 * a12) / det, sj.candidate.low, sj.candidate.high);
      const double pk = std::clamp(sk.p0 + (a11 * b2 - a12 * b1) / det, sk.candidate.low, sk.candidate.high);
      const double xj = pj - sj.p0, xk = pk - sk.p0;
      double rr = 0;
      for (std::size_t i = 0; i < d.size(); ++i) {
        const double e = d[i] - xj * sig[j][i] - xk * sig[k][i];
        rr += e * e;
      }
      const double f = 1.0 - rr / dd;
      if (f < best_single + o.pair_gain) continue;
      if (std::abs(xj) * std::sqrt(a11) < o.min_step_z || std::abs(xk) * std::sqrt(a22) < o.min_step_z) continue;
      out.pairs.push_back({sj.candidate.effect, sk.candidate.effect, pj, pk, f});
    }
  std::stable_sort(out.pairs.begin(), out.pairs.end(), [](const PairedCandidates& a, const PairedCandidates& b) {
    return a.explained_fraction > b.explained_fraction;
  });
  return out;
}

}  // namespace diagnose
