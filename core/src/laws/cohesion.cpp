// Host side of the cohesion parts (kernels/laws/cohesion.inl): the names, validation and the law
// record's fields. Cohesion adds no stiffness of its own that
// the time step must resolve (its force grows with the overlap at most as 2 pi k (r_a + r_b), far
// below kn for the energy densities of wet pellets, and it is attractive: it softens the contact).
#include "cohesion.hpp"

#include <algorithm>
#include <cmath>

#include "../validate.hpp"

namespace dem::detail {

#define DEM_COHESION_X(name, part)                                                       \
  static_assert(static_cast<unsigned>(CohesionModel::name) == kernels::kCohesion_##name, \
                "CohesionModel::" #name " is not kernels/laws/models.hpp's code");
DEM_COHESION_MODELS(DEM_COHESION_X)
#undef DEM_COHESION_X

Status validate_cohesion(const std::string& p, const ContactLaw& law) {
  if (static_cast<unsigned>(law.cohesion) >= kernels::kCohesionModels)
    return Status::error(StatusCode::invalid_parameter, p + ".cohesion: not none, sjkr, sjkr2 or liquid_bridge");
  Status s =
      check_range(p + ".cohesion_energy_density", law.cohesion_energy_density, 0.0, Bound::closed, 1e12, Bound::closed);
  if (s.ok()) s = check_range(p + ".bridge_volume", law.bridge_volume, 0.0, Bound::open, 1e-3, Bound::closed);
  if (s.ok()) s = check_range(p + ".surface_tension", law.surface_tension, 0.0, Bound::closed, 10.0, Bound::closed);
  if (s.ok()) s = check_range(p + ".contact_angle", law.contact_angle, 0.0, Bound::closed, M_PI / 2, Bound::closed);
  if (s.ok()) s = check_range(p + ".liquid_viscosity", law.liquid_viscosity, 0.0, Bound::closed, 1e4, Bound::closed);
  if (s.ok()) s = check_range(p + ".bridge_min_gap", law.bridge_min_gap, 0.0, Bound::open, 1.0, Bound::closed);
  return s;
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
}

double bridge_reach(const std::vector<kernels::LawRecord>& table) {
  double reach = 0.0;
  for (const kernels::LawRecord& r : table) reach = std::max(reach, r.bridge_rupture);
  return reach;
}

}  // namespace dem::detail
