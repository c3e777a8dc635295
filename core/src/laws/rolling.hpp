// Host side of the rolling-resistance parts (kernels/laws/rolling.inl).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "dem/config.hpp"
#include "dem/status.hpp"
#include "pass_args.hpp"

namespace dem::detail {

/// The mixed law's rolling model and coefficients of two materials' laws a and b, into m.
void mix_rolling(const ContactLaw& a, const ContactLaw& b, ContactLaw& m);
/// The record's rolling fields (mu_r = eta_r = 0 for `none`).
void fill_rolling(const ContactLaw& law, kernels::LawRecord& r);
/// The rolling spring's quarter-period on the smallest particle [s] (infinite for cdt and none);
/// kn, kt the law's stiffnesses for that particle.
double rolling_quarter_period(const ContactLaw& law, double kn, double kt, double m_min, double r_min);

}  // namespace dem::detail
