// Host side of the rolling-resistance parts (kernels/laws/rolling.inl): the names, validation,
// the law record's fields and its stiffest mode for the time step.
#include "rolling.hpp"

#include <cmath>

#include "../validate.hpp"

namespace dem::detail {

#define DEM_ROLLING_X(name, part)                                                      \
  static_assert(static_cast<unsigned>(RollingModel::name) == kernels::kRolling_##name, \
                "RollingModel::" #name " is not kernels/laws/models.hpp's code");
DEM_ROLLING_MODELS(DEM_ROLLING_X)
#undef DEM_ROLLING_X

Status validate_rolling(const std::string& p, const ContactLaw& law) {
  if (static_cast<unsigned>(law.rolling) >= kernels::kRollingModels)
    return Status::error(StatusCode::invalid_parameter, p + ".rolling: not none, cdt, epsd or epsd2");
  Status s = check_range(p + ".rolling_friction", law.rolling_friction, 0.0, Bound::closed, 10.0, Bound::closed);
  if (s.ok()) s = check_range(p + ".rolling_damping", law.rolling_damping, 0.0, Bound::closed, 10.0, Bound::closed);
  return s;
}

void fill_rolling(const ContactLaw& law, kernels::LawRecord& r) {
  const bool on = law.rolling != RollingModel::none;
  r.rolling_friction = on ? law.rolling_friction : 0.0;
  r.rolling_damping = on ? law.rolling_damping : 0.0;
}

double rolling_quarter_period(const ContactLaw& law, double kn, double kt, double m_min, double r_min) {
  // the rolling spring on the particle's own inertia, R* up to r (a wall): omega^2 = kr / (2/5 m r^2)
  const double mu = law.rolling_friction, r = r_min;
  double kr = 0.0;
  if (law.rolling == RollingModel::epsd) kr = 2.25 * kn * mu * mu * r * r;
  if (law.rolling == RollingModel::epsd2) kr = kt * r * r;
  if (!(kr > 0.0)) return INFINITY;
  return 0.5 * M_PI / std::sqrt(kr / (0.4 * m_min * r * r));
}

}  // namespace dem::detail
