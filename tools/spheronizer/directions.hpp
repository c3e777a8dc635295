// Directions of change against REF, as the seed's Tables 3-4 are read in issue 6: a change is
// "same" when it is below 5 % of REF; for our values also when it lies within two standard errors
// (combined from REF and the variation). Otherwise "up" or "down".
#pragma once
#include <cmath>
#include <string>

namespace spheronizer {

/// se_* < 0: no standard errors (the seed's numbers): the 5 % rule alone.
inline std::string direction(double ref, double value, double se_ref = -1.0, double se_value = -1.0) {
  const double change = value - ref;
  if (std::abs(change) < 0.05 * std::abs(ref)) return "same";
  if (se_ref >= 0.0 && se_value >= 0.0 && std::abs(change) <= 2.0 * std::hypot(se_ref, se_value)) return "same";
  return change > 0 ? "up" : "down";
}

}  // namespace spheronizer
