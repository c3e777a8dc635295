// The rule shared by the kinds of law part that a world runs one model of (rolling, cohesion).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "dem/config.hpp"
#include "dem/status.hpp"

namespace dem::detail {

/// The one model of a kind (`code` of a law, 0 = none) the world's laws (n x n) use, or an error
/// naming the two pairs that differ and `kind` (its field's name; `names` its models' names).
template <class Code>
Status one_model_per_world(const std::vector<ContactLaw>& laws, std::size_t n, Code code, const char* kind,
                           const char* const* names, std::uint32_t& model) {
  model = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < laws.size(); ++i) {
    const std::uint32_t m = code(laws[i]);
    if (m == 0) continue;
    if (model != 0 && m != model)
      return Status::error(StatusCode::invalid_parameter,
                           "contact_law[" + std::to_string(i / n) + "," + std::to_string(i % n) + "]." + kind + ": " +
                               names[m] + ", but contact_law[" + std::to_string(first / n) + "," +
                               std::to_string(first % n) + "] uses " + names[model] + "; a world has one " + kind +
                               " model (set " + kind + " = none for pairs without)");
    if (model == 0) first = i;
    model = m;
  }
  return Status::success();
}

}  // namespace dem::detail
