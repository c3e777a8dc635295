// Which candidate effect explains a located mismatch (issue 18, part 3). The discrepancy in units
// of its uncertainty, d_i = (recording_i - model_i) / sigma_i over the observables both sides have,
// is set against each candidate's signature, s_i = (O_i(p1) - O_i(p0)) / sigma_i per unit of its
// parameter, measured by two branches of the model (the effect at p1, the baseline continued):
// the best step a = (d . s) / (s . s), kept inside the prior range, leaves the residual
// r = d - a s; the candidate explains 1 - |r|^2 / |d|^2 of the discrepancy. Candidates are ranked
// by that; two whose signatures point the same way (|cos| above `same_direction`) cannot be told
// apart on these observables and are reported together; a pair fitted together that explains
// clearly more than the best one alone (by `pair_gain`, each step significant) is reported as two
// effects at once.
#pragma once
#include <string>
#include <vector>

#include "candidates.hpp"
#include "locate.hpp"
#include "observables.hpp"

namespace diagnose {

struct Signature {
  Candidate candidate;
  double p0 = 0, p1 = 0;  ///< the baseline's value and the branch's [the parameter's unit]
  ObservableSet at_p0, at_p1;
};

struct RankedCandidate {
  Candidate candidate;
  double estimate = 0;            ///< p0 + a, inside [low, high]
  double explained_fraction = 0;  ///< 1 - |r|^2 / |d|^2
  double misfit_before = 0;       ///< |d|^2 / n (mean square z)
  double misfit_after = 0;        ///< |r|^2 / n
  double signature_norm = 0;      ///< |s| * |p1 - p0|: how far the branch moved the observables [sigma]
  std::vector<std::string> indistinguishable_from;  ///< effects with the same signature direction
};

struct PairedCandidates {
  std::string first, second;
  double estimate_first = 0, estimate_second = 0;
  double explained_fraction = 0;
};

struct Explanation {
  std::vector<RankedCandidate> ranked;  ///< best first
  std::vector<PairedCandidates> pairs;  ///< two effects at once, best first (empty: one suffices)
  std::size_t observables = 0;          ///< used in d
};

struct ExplainOptions {
  double same_direction = 0.95;  ///< |cos| of two signatures above which they cannot be told apart
  double pair_gain = 0.15;       ///< a pair must explain this much more than the best single
  double min_step_z = 3.0;       ///< each of a pair's steps must move the observables this many sigma
};

Explanation explain(const Located& located, const std::vector<Signature>& signatures, const ExplainOptions& o = {});

}  // namespace diagnose
