// Host side of the seed's law (kernels/laws/normal_walton_braun.inl, tangential_cundall_strack.inl).
#pragma once
#include "dem/config.hpp"
#include "pass_args.hpp"

namespace dem::detail {

/// The record's fields of eq. 3-4 with the viscous term and the Cundall-Strack spring (K2 = K1/e^2,
/// delta_0's fraction, the dashpots' prefactors, kt, mu). Filled for every law (mu is read by both
/// contact models).
void fill_walton_braun(const ContactLaw& law, kernels::LawRecord& r);

/// The stiffnesses the time step must resolve [N/m]: the unloading branch K2 and kt.
struct StiffestModes {
  double normal, tangential;
};
StiffestModes walton_braun_stiffest(const ContactLaw& law);

}  // namespace dem::detail
