#include "validate.hpp"

#include "laws/models.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace dem::detail {

Status check_range(std::string_view name, double value, double lo, Bound lo_kind, double hi, Bound hi_kind) {
  const bool above = lo_kind == Bound::open ? value > lo : value >= lo;
  const bool below = hi_kind == Bound::open ? value < hi : value <= hi;
  if (std::isfinite(value) && above && below) return Status::success();
  std::ostringstream m;
  m.precision(17);
  m << "parameter '" << name << "' = " << value << " is outside the allowed range "
    << (lo_kind == Bound::open ? "(" : "[") << lo << ", " << hi << (hi_kind == Bound::open ? ")" : "]");
  return Status::error(StatusCode::invalid_parameter, m.str());
}

Status check_finite_vec(std::string_view name, const Vec3& v, double max_abs) {
  const std::string n(name);
  for (auto [c, x] : {std::pair{".x", v.x}, std::pair{".y", v.y}, std::pair{".z", v.z}}) {
    Status s = check_range(n + c, x, -max_abs, Bound::closed, max_abs, Bound::closed);
    if (!s.ok()) return s;
  }
  return Status::success();
}

Status check_entries(std::string_view name, std::size_t n, std::string_view other, std::size_t m, bool may_be_empty) {
  if (n == m || (may_be_empty && n == 0)) return Status::success();
  return Status::error(StatusCode::invalid_parameter, "parameter '" + std::string(name) + "' must " +
                                                          (may_be_empty ? "be empty or " : "") +
                                                          "have as many entries as '" + std::string(other) + "' (" +
                                                          std::to_string(n) + " vs " + std::to_string(m) + ")");
}

Status check_direction(std::string_view name, const Vec3& v) {
  Status s = check_finite_vec(name, v, 1e12);
  if (!s.ok()) return s;
  if (!(v.x * v.x + v.y * v.y + v.z * v.z > 1e-24))
    return Status::error(StatusCode::invalid_parameter,
                         "parameter '" + std::string(name) + "' must be a non-zero vector (|v| > 1e-12)");
  return Status::success();
}

Status validate(const WorldConfig& c) {
  Status s = check_finite_vec("config.domain_min", c.domain_min, 1e6);
  if (s.ok()) s = check_finite_vec("config.domain_max", c.domain_max, 1e6);
  if (!s.ok()) return s;
  const double lo[3] = {c.domain_min.x, c.domain_min.y, c.domain_min.z};
  const double hi[3] = {c.domain_max.x, c.domain_max.y, c.domain_max.z};
  const char* axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d)
    if (!(hi[d] > lo[d]))
      return Status::error(StatusCode::invalid_parameter, std::string("parameter 'config.domain_max.") + axis[d] +
                                                              "' must exceed 'config.domain_min." + axis[d] + "'");
  if (s = check_finite_vec("config.gravity", c.gravity, 1e4); !s.ok()) return s;
  if (c.quarter_wedge && (c.gravity.x != 0.0 || c.gravity.y != 0.0))
    return Status::error(StatusCode::invalid_parameter,
                         "parameter 'config.gravity' must be along z with config.quarter_wedge (the same after a "
                         "quarter turn about z)");
  if (s = check_range("config.quarter_wedge_margin", c.quarter_wedge_margin, -1.0, Bound::closed, 1.0, Bound::closed);
      !s.ok())
    return s;
  if (s = check_range("config.air_drag.density", c.air_drag.density, 0.0, Bound::open, 1e4, Bound::closed); !s.ok())
    return s;
  if (s = check_range("config.air_drag.viscosity", c.air_drag.viscosity, 0.0, Bound::open, 10.0, Bound::closed);
      !s.ok())
    return s;
  if (s = check_range("config.time_step", c.time_step, 0.0, Bound::closed, 1.0, Bound::closed); !s.ok()) return s;
  if (s = check_range("config.steps_per_quarter_period", c.steps_per_quarter_period, 3.0, Bound::closed, 1e6,
                      Bound::closed);
      !s.ok())
    return s;
  if (c.skin >= 0.0 || !std::isfinite(c.skin))
    if (s = check_range("config.skin", c.skin, 0.0, Bound::closed, 1.0, Bound::closed); !s.ok()) return s;
  if (s = check_range("config.interaction_range", c.interaction_range, 0.0, Bound::closed, 1.0, Bound::closed); !s.ok())
    return s;
  if (s = check_finite_vec("config.skin_frame_point", c.skin_frame_point, 1e6); !s.ok()) return s;
  if (s = check_finite_vec("config.skin_frame_axis", c.skin_frame_axis, 1e12); !s.ok()) return s;
  if (s = check_range("config.max_initial_overlap_fraction", c.max_initial_overlap_fraction, 0.0, Bound::closed, 1.0,
                      Bound::closed);
      !s.ok())
    return s;
  return check_range("config.thread_count", c.thread_count, 1, Bound::closed, 1024, Bound::closed);
}

Status validate(std::string_view prefix, const ContactLaw& law) {
  const std::string p(prefix);
  // the model codes and the parts' parameters, from the one list (dem/contact_models.hpp)
  auto code = [&](const char* field, unsigned value, unsigned count, const char* const* names) {
    if (value < count) return Status::success();
    std::string list;
    for (unsigned k = 0; k < count; ++k) list += std::string(k ? ", " : "") + names[k];
    return Status::error(StatusCode::invalid_parameter,
                         p + "." + field + ": " + std::to_string(value) + " is not one of " + list);
  };
  if (Status s = code("model", static_cast<unsigned>(law.model), kernels::kModels, kernels::kModelNames); !s.ok())
    return s;
  if (Status s = code("rolling", static_cast<unsigned>(law.rolling), kernels::kRollingModels, kernels::kRollingNames);
      !s.ok())
    return s;
  if (Status s =
          code("cohesion", static_cast<unsigned>(law.cohesion), kernels::kCohesionModels, kernels::kCohesionNames);
      !s.ok())
    return s;
#define DEM_PARAMETER_X(name, initial, lo, lo_closed, hi, hi_closed, what)                             \
  if (Status s = check_range(p + "." #name, law.name, lo, lo_closed ? Bound::closed : Bound::open, hi, \
                             hi_closed ? Bound::closed : Bound::open);                                 \
      !s.ok())                                                                                         \
    return s;
  DEM_PART_PARAMETERS(DEM_PARAMETER_X)
#undef DEM_PARAMETER_X
  if (law.model == ContactModel::hertz) {
    Status s = check_range(p + ".young_modulus", law.young_modulus, 0.0, Bound::open, 1e12, Bound::closed);
    if (s.ok()) s = check_range(p + ".shear_modulus", law.shear_modulus, 0.0, Bound::open, 1e12, Bound::closed);
    if (s.ok()) s = check_range(p + ".restitution", law.restitution, 0.0, Bound::open, 1.0, Bound::closed);
    if (s.ok()) s = check_range(p + ".friction", law.friction, 0.0, Bound::closed, 100.0, Bound::closed);
    return s;
  }
  if (law.model == ContactModel::hooke || law.model == ContactModel::hooke_hysteresis) {
    Status s = check_range(p + ".young_modulus", law.young_modulus, 0.0, Bound::open, 1e12, Bound::closed);
    if (s.ok()) s = check_range(p + ".restitution", law.restitution, 0.0, Bound::open, 1.0, Bound::closed);
    if (s.ok()) s = check_range(p + ".friction", law.friction, 0.0, Bound::closed, 100.0, Bound::closed);
    if (s.ok())
      s = check_range(p + ".characteristic_velocity", law.characteristic_velocity, 0.0, Bound::open, 1e3,
                      Bound::closed);
    return s;
  }
  Status s = check_range(p + ".k_load", law.k_load, 0.0, Bound::open, 1e12, Bound::closed);
  if (s.ok()) s = check_range(p + ".restitution", law.restitution, 0.0, Bound::open, 1.0, Bound::closed);
  if (s.ok()) s = check_range(p + ".friction", law.friction, 0.0, Bound::closed, 100.0, Bound::closed);
  if (s.ok())
    s = check_range(p + ".tangential_stiffness_ratio", law.tangential_stiffness_ratio, 0.0, Bound::open, 100.0,
                    Bound::closed);
  if (s.ok())
    s = check_range(p + ".normal_damping_ratio", law.normal_damping_ratio, 0.0, Bound::closed, 10.0, Bound::closed);
  if (s.ok())
    s = check_range(p + ".tangential_damping_ratio", law.tangential_damping_ratio, 0.0, Bound::closed, 10.0,
                    Bound::closed);
  return s;
}

}  // namespace dem::detail

namespace dem {
ContactLaw liggghts_hertz_law(double young_i, double poisson_i, double young_j, double poisson_j, double restitution,
                              double friction) {
  ContactLaw l = liggghts_hooke_law(young_i, poisson_i, young_j, poisson_j, restitution, friction);
  l.model = ContactModel::hertz;
  l.shear_modulus = 1.0 / (2.0 * (2.0 - poisson_i) * (1.0 + poisson_i) / young_i +
                           2.0 * (2.0 - poisson_j) * (1.0 + poisson_j) / young_j);
  return l;
}

ContactLaw liggghts_hooke_law(double young_i, double poisson_i, double young_j, double poisson_j, double restitution,
                              double friction, double characteristic_velocity) {
  ContactLaw l;
  l.model = ContactModel::hooke;
  l.young_modulus = 1.0 / ((1.0 - poisson_i * poisson_i) / young_i + (1.0 - poisson_j * poisson_j) / young_j);
  l.restitution = restitution;
  l.friction = friction;
  l.characteristic_velocity = characteristic_velocity;
  return l;
}
}  // namespace dem

namespace dem::detail {
Status validate(const MaterialDef& m) {
  Status s = check_range("material.density", m.density, 0.0, Bound::open, 1e5, Bound::closed);
  if (!s.ok()) return s;
  return validate("material.contact", m.contact);
}

}  // namespace dem::detail
