// Host side of the cohesion parts (kernels/laws/cohesion.inl, liquid_bridge.inl): the law record's
// fields and the mixing rule (the names and the parameters' ranges are dem/contact_models.hpp's). Cohesion adds no
// stiffness of its own that the time step must resolve (its force grows with the overlap at most as 2 pi k (r_a + r_b),
// far below kn for the energy densities of wet pellets, and it is attractive: it softens the contact).
#include "cohesion.hpp"

#include <algorithm>
#include <cmath>

#include "../validate.hpp"

namespace dem::detail {

void mix_cohesion(const ContactLaw& a, const ContactLaw& b, ContactLaw& m) {
  auto mean = [](double x, double y) { return 0.5 * (x + y); };
  // the model of the one that has one (two different ones are unmixable), k's mean with `none` as 0
  m.cohesion = a.cohesion != CohesionModel::none ? a.cohesion : b.cohesion;
  auto energy = [](const ContactLaw& l) { return l.cohesion == CohesionModel::none ? 0.0 : l.cohesion_energy_density; };
  m.cohesion_energy_density = mean(energy(a), energy(b));
  m.cohesion_tangential_reduce = (a.cohesion != CohesionModel::none && a.cohesion_tangential_reduce) ||
                                 (b.cohesion != CohesionModel::none && b.cohesion_tangential_reduce);
  // a liquid bridge's liquid and volume: the mean of the two that have one (else the one's own)
  const bool wa = a.cohesion == CohesionModel::liquid_bridge, wb = b.cohesion == CohesionModel::liquid_bridge;
  auto wet = [&](double ContactLaw::*f) { return wa && wb ? mean(a.*f, b.*f) : wa ? a.*f : wb ? b.*f : m.*f; };
  m.bridge_volume = wet(&ContactLaw::bridge_volume);
  m.surface_tension = wet(&ContactLaw::surface_tension);
  m.contact_angle = wet(&ContactLaw::contact_angle);
  m.liquid_viscosity = wet(&ContactLaw::liquid_viscosity);
  m.bridge_min_gap = wet(&ContactLaw::bridge_min_gap);
}

void fill_cohesion(const ContactLaw& law, kernels::LawRecord& r) {
  const bool energy = law.cohesion == CohesionModel::sjkr || law.cohesion == CohesionModel::sjkr2;
  r.cohesion_energy_density = energy ? law.cohesion_energy_density : 0.0;
  const bool bridge = law.cohesion == CohesionModel::liquid_bridge;
  // Lian et al. (1993): S_c = (1 + theta/2) V^(1/3); Willett's 2 pi R gamma cos(theta), R = 2 R*
  r.bridge_rupture = bridge ? (1.0 + 0.5 * law.contact_angle) * std::cbrt(law.bridge_volume) : 0.0;
  r.bridge_tension = bridge ? 4.0 * M_PI * law.surface_tension * std::cos(law.contact_angle) : 0.0;
  r.bridge_inv_volume = bridge ? 1.0 / law.bridge_volume : 0.0;
  r.bridge_viscous = bridge ? 6.0 * M_PI * law.liquid_viscosity : 0.0;
  r.bridge_min_gap = bridge ? law.bridge_min_gap : 1.0;  // not 0: the viscous term's 0 / 0 at touch
  r.cohesion_reduce = law.cohesion != CohesionModel::none && law.cohesion_tangential_reduce ? 1.0 : 0.0;
}

double bridge_reach(const std::vector<kernels::LawRecord>& table) {
  double reach = 0.0;
  for (const kernels::LawRecord& r : table) reach = std::max(reach, r.bridge_rupture);
  return reach;
}

}  // namespace dem::detail
