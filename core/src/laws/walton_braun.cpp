// Host side of the seed's law: its record and its stiffest modes for the time step.
#include "walton_braun.hpp"

#include <cmath>

namespace dem::detail {

void fill_walton_braun(const ContactLaw& l, kernels::LawRecord& r) {
  r.k_load = l.k_load;
  r.k_unload = l.k_load / (l.restitution * l.restitution);  // eq. 4: K2 = K1 / e^2
  r.plastic_fraction = 1.0 - r.k_load / r.k_unload;         // delta_0 = delta_max (1 - K1/K2)
  r.damping_load = 2.0 * l.normal_damping_ratio * std::sqrt(r.k_load);
  r.damping_unload = 2.0 * l.normal_damping_ratio * std::sqrt(r.k_unload);
  r.k_tangential = l.tangential_stiffness_ratio * l.k_load;
  r.inv_k_tangential = 1.0 / r.k_tangential;
  r.damping_tangential = 2.0 * l.tangential_damping_ratio * std::sqrt(r.k_tangential);
  r.friction = l.friction;
}

StiffestModes walton_braun_stiffest(const ContactLaw& l) {
  return {l.k_load / (l.restitution * l.restitution), l.tangential_stiffness_ratio * l.k_load};
}

}  // namespace dem::detail
