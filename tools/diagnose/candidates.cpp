#include "candidates.hpp"

#include "atomic_file.hpp"

namespace diagnose {
namespace {
std::string fmt(double v) { return dem_tools::shortest_decimal(v); }

double pair_or(const std::optional<double>& p, double fallback) { return p ? *p : fallback; }
}  // namespace

const char* kind_name(EffectKind k) { return k == EffectKind::missing_physics ? "missing_physics" : "recalibration"; }

std::vector<Candidate> candidate_library(const spheronizer::Config& c) {
  using spheronizer::Config;
  std::vector<Candidate> out;
  auto add = [&](Candidate k) { out.push_back(std::move(k)); };
  const bool has_rolling = c.rolling_model != "none";
  const bool has_cohesion = c.cohesion_model != "none";
  const bool sized = c.size_distribution != "constant";
  // rolling resistance: LIGGGHTS' cdt (constant directional torque), mu_r of pairs and walls alike
  add({"rolling_resistance",
       has_rolling ? EffectKind::recalibration : EffectKind::missing_physics,
       "material.rolling_friction",
       "-",
       has_rolling ? c.rolling_friction : 0.0,
       0.0,
       0.2,
       has_rolling ? std::vector<std::string>{} : std::vector<std::string>{"material.rolling=cdt"},
       {{"material.rolling_friction_wall", 1.0}},
       false});
  // cohesion: LIGGGHTS' sjkr, k of pairs and walls alike [J/m^3]. Its runs fill anew: cohesion
  // shapes the bed while it forms (pellets held on the wall and the lid from the spin-up on), which
  // a branch from the cohesionless spun-up state never reaches (the development set's strong
  // cohesion: branches fitted 18945 J/m^3 for 12000, and the filled-anew check was 3x worse)
  if (c.cohesion_model != "liquid_bridge")
    add({"cohesion",
         has_cohesion ? EffectKind::recalibration : EffectKind::missing_physics,
         "material.cohesion_energy_density",
         "J/m^3",
         has_cohesion ? c.cohesion_energy_density : 0.0,
         0.0,
         2e4,
         has_cohesion ? std::vector<std::string>{} : std::vector<std::string>{"material.cohesion=sjkr"},
         {{"material.cohesion_energy_density_wall", 1.0}},
         true});
  // a size spread: a normal distribution of the radius by number about PS, sd [mm]
  add({"size_distribution",
       sized ? EffectKind::recalibration : EffectKind::missing_physics,
       "size.sd",
       "mm",
       sized ? 1e3 * c.size_sd : 0.0,
       0.0,
       0.25 * 1e3 * c.pellet_radius,
       sized ? std::vector<std::string>{} : std::vector<std::string>{"size.distribution=normal", "size.truncation=2"},
       {},
       true});
  add({"wall_friction",
       EffectKind::recalibration,
       "pair.particle_wall.CoF",
       "-",
       pair_or(c.pair[1].friction, c.friction),
       0.05,
       1.5,
       {},
       {},
       false});
  add({"plate_friction",
       EffectKind::recalibration,
       "pair.particle_plate.CoF",
       "-",
       pair_or(c.pair[2].friction, c.friction),
       0.05,
       1.5,
       {},
       {},
       false});
  add({"particle_friction",
       EffectKind::recalibration,
       "pair.particle_particle.CoF",
       "-",
       pair_or(c.pair[0].friction, c.friction),
       0.05,
       1.5,
       {},
       {},
       false});
  // the pellets' restitution: process.CoR, or the pair's own key where the case gives one
  if (c.pair[0].restitution)
    add({"restitution",
         EffectKind::recalibration,
         "pair.particle_particle.CoR",
         "-",
         *c.pair[0].restitution,
         0.05,
         0.95,
         {},
         {},
         false});
  else
    add({"restitution", EffectKind::recalibration, "process.CoR", "-", c.restitution, 0.05, 0.95, {}, {}, false});
  // a restitution that falls with the impact: Walton-Braun with K2 stiffening with the peak force
  if (c.contact_model == "walton_braun" || c.contact_model == "walton_braun_peak")
    add({"restitution_speed_dependence",
         c.contact_model == "walton_braun_peak" ? EffectKind::recalibration : EffectKind::missing_physics,
         "material.peak_force_stiffening",
         "1/m",
         c.peak_force_stiffening,
         0.0,
         5e4,
         c.contact_model == "walton_braun_peak" ? std::vector<std::string>{}
                                                : std::vector<std::string>{"material.model=walton_braun_peak"},
         {},
         false});
  if (c.contact_model == "walton_braun" || c.contact_model == "walton_braun_peak")
    add({"stiffness",
         EffectKind::recalibration,
         "process.ST",
         "N/mm",
         1e-3 * c.stiffness,
         0.2,
         3.2,
         {},
         c.stiffness_wall_given
             ? std::vector<std::pair<std::string, double>>{{"process.ST_wall", c.stiffness_wall / c.stiffness}}
             : std::vector<std::pair<std::string, double>>{},
         false});
  else
    add({"stiffness",
         EffectKind::recalibration,
         "material.young_particle",
         "Pa",
         c.young_particle,
         0.25 * c.young_particle,
         4.0 * c.young_particle,
         {},
         {{"material.young_wall", c.young_wall / c.young_particle}},
         false});
  // drag in the gas: Schiller-Naumann, its strength through the gas density [kg/m^3]
  add({"drag",
       c.air_drag ? EffectKind::recalibration : EffectKind::missing_physics,
       "air.density",
       "kg/m^3",
       c.air_drag ? c.air_density : 0.0,
       0.0,
       20.0,
       c.air_drag ? std::vector<std::string>{} : std::vector<std::string>{"air.drag=1"},
       {},
       false});
  return out;
}

std::vector<std::string> candidate_settings(const Candidate& k, double value) {
  std::vector<std::string> s = k.switch_on;
  s.push_back(k.parameter + "=" + fmt(value));
  for (const auto& [key, ratio] : k.tied) s.push_back(key + "=" + fmt(value * ratio));
  return s;
}

dem::Result<spheronizer::Config> with_candidate(const spheronizer::Config& baseline, const Candidate& k, double value) {
  if (!(value >= k.low && value <= k.high))
    return dem::Status::error(dem::StatusCode::invalid_parameter, k.effect + ": " + k.parameter + " = " + fmt(value) +
                                                                      " outside its prior range [" + fmt(k.low) + ", " +
                                                                      fmt(k.high) + "] " + k.unit);
  spheronizer::Config c = baseline;
  // a missing term at its neutral value is the baseline itself (no spread, no drag, no rolling, ...)
  if (k.kind == EffectKind::missing_physics && value == k.baseline) return c;
  for (const std::string& line : candidate_settings(k, value))
    if (auto s = spheronizer::apply_set(c, line); !s.ok()) return s;
  if (auto s = spheronizer::check_config(c); !s.ok()) return s;
  return c;
}

}  // namespace diagnose
