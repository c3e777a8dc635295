// The library of candidate effects (issue 18, part 3): each an engine model with one fittable
// parameter (a `spheronizer run` key, in the file's units) and a prior range. An effect is
// missing physics when the baseline lacks the term (no rolling resistance, no cohesion, one pellet
// size, a restitution that does not depend on the impact, no drag) and a recalibration when the
// baseline has it with another value (the frictions, the restitution, the stiffness).
#pragma once
#include <string>
#include <vector>

#include <dem/status.hpp>

#include "config.hpp"

namespace diagnose {

enum class EffectKind { missing_physics, recalibration };
const char* kind_name(EffectKind k);

struct Candidate {
  std::string effect;  ///< rolling_resistance, cohesion, size_distribution, wall_friction, ...
  EffectKind kind = EffectKind::recalibration;
  std::string parameter;     ///< the key fitted, e.g. "pair.particle_wall.CoF"
  std::string unit;          ///< of the key in the file ("-", "J/m^3", "mm", "N/mm", "1/m", "kg/m^3", "Pa")
  double baseline = 0;       ///< the baseline's value of the key (the term off: its neutral value)
  double low = 0, high = 0;  ///< prior range
  /// settings that switch the term on (missing physics), applied before the parameter
  std::vector<std::string> switch_on;
  /// keys that follow the parameter: set to value * ratio (e.g. the wall's rolling friction)
  std::vector<std::pair<std::string, double>> tied;
  /// the pellets themselves change (a size spread), or the effect shapes the bed as it forms
  /// (cohesion): its runs fill anew instead of branching from the shared spun-up state
  bool needs_refill = false;
};

/// The library for this baseline (its laws decide which effects are missing physics and which
/// stiffness key applies: ST for walton_braun, the Young's moduli for hooke and hertz).
std::vector<Candidate> candidate_library(const spheronizer::Config& baseline);

/// The baseline with the candidate's term on and its parameter at `value` (inside [low, high],
/// else an error naming the parameter and the range).
dem::Result<spheronizer::Config> with_candidate(const spheronizer::Config& baseline, const Candidate& k, double value);

/// The `--set` lines that make the candidate's model from the baseline (for the improved TOML).
std::vector<std::string> candidate_settings(const Candidate& k, double value);

}  // namespace diagnose
