// Host side of the cohesion parts (kernels/laws/cohesion.inl).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "dem/config.hpp"
#include "dem/status.hpp"
#include "pass_args.hpp"

namespace dem::detail {

/// The mixed law's cohesion model and parameters of two materials' laws a and b, into m.
void mix_cohesion(const ContactLaw& a, const ContactLaw& b, ContactLaw& m);
/// The record's cohesion field (k = 0 for `none`).
void fill_cohesion(const ContactLaw& law, kernels::LawRecord& r);
/// The largest liquid-bridge rupture gap of the table [m] (0 without bridges): the contacts'
/// reach beyond touching, which the candidate search must cover.
double bridge_reach(const std::vector<kernels::LawRecord>& table);

}  // namespace dem::detail
