// Host side of the rolling-resistance parts (kernels/laws/rolling.inl): the law record's fields,
// the mixing rule and the stiffest mode for the time step (the names and the parameters' ranges
// are dem/contact_models.hpp's).
#include "rolling.hpp"

#include <cmath>

#include "../validate.hpp"

namespace dem::detail {

void mix_rolling(const ContactLaw& a, const ContactLaw& b, ContactLaw& m) {
  // the model of the one that has one (two different ones are unmixable), the coefficients' mean
  // with `none` counting as 0
  m.rolling = a.rolling != RollingModel::none ? a.rolling : b.rolling;
  auto coefficient = [](const ContactLaw& l, double v) { return l.rolling == RollingModel::none ? 0.0 : v; };
  m.rolling_friction = 0.5 * (coefficient(a, a.rolling_friction) + coefficient(b, b.rolling_friction));
  m.rolling_damping = 0.5 * (coefficient(a, a.rolling_damping) + coefficient(b, b.rolling_damping));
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
