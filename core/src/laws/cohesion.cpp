// Host side of the cohesion parts (kernels/laws/cohesion.inl): the names, validation, the law
// record's field and the world's one cohesion model. Cohesion adds no stiffness of its own that
// the time step must resolve (its force grows with the overlap at most as 2 pi k (r_a + r_b), far
// below kn for the energy densities of wet pellets, and it is attractive: it softens the contact).
#include "cohesion.hpp"

#include "../validate.hpp"

namespace dem::detail {

#define DEM_COHESION_X(name, part)                                                       \
  static_assert(static_cast<unsigned>(CohesionModel::name) == kernels::kCohesion_##name, \
                "CohesionModel::" #name " is not kernels/laws/models.hpp's code");
DEM_COHESION_MODELS(DEM_COHESION_X)
#undef DEM_COHESION_X

Status validate_cohesion(const std::string& p, const ContactLaw& law) {
  if (static_cast<unsigned>(law.cohesion) >= kernels::kCohesionModels)
    return Status::error(StatusCode::invalid_parameter, p + ".cohesion: not none, sjkr or sjkr2");
  return check_range(p + ".cohesion_energy_density", law.cohesion_energy_density, 0.0, Bound::closed, 1e12,
                     Bound::closed);
}

void fill_cohesion(const ContactLaw& law, kernels::LawRecord& r) {
  r.cohesion_energy_density = law.cohesion != CohesionModel::none ? law.cohesion_energy_density : 0.0;
}

Status world_cohesion_model(const std::vector<ContactLaw>& laws, std::size_t n, std::uint32_t& model) {
  model = kernels::kCohesion_none;
  std::size_t first = 0;
  for (std::size_t i = 0; i < laws.size(); ++i) {
    const auto m = static_cast<std::uint32_t>(laws[i].cohesion);
    if (m == kernels::kCohesion_none) continue;
    if (model != kernels::kCohesion_none && m != model)
      return Status::error(StatusCode::invalid_parameter,
                           "contact_law[" + std::to_string(i / n) + "," + std::to_string(i % n) + "].cohesion: " +
                               kernels::kCohesionNames[m] + ", but contact_law[" + std::to_string(first / n) + "," +
                               std::to_string(first % n) + "] uses " + kernels::kCohesionNames[model] +
                               "; a world has one cohesion model (set cohesion = none for pairs without)");
    if (model == kernels::kCohesion_none) first = i;
    model = m;
  }
  return Status::success();
}

}  // namespace dem::detail
