#include "config.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include "atomic_file.hpp"
#include "size_distribution.hpp"

namespace spheronizer {

const char* ref_toml() {
  return R"(# The seed's REF case (Table 2): 600 g of r = 2 mm pellets at 1000 rpm.
[process]
ROT = 1000.0      # plate speed [rpm]
LOAD = 600.0      # pellet mass [g]
PS = 2.0          # pellet radius [mm]
CoR = 0.25        # coefficient of restitution, eq. 4
ST = 0.8          # loading stiffness K1, particle-particle [N/mm]; ST_wall (particle-wall) follows it unless given
CoF = 1.0         # coefficient of friction

[material]
density = 1500.0  # [kg/m^3] (not stated by the seed)
damping = 0.0     # zeta of the viscous term (0: eq. 4's restitution exactly)
model = "walton_braun"        # walton_braun | hooke (LIGGGHTS' linear spring-dashpot, for the peer comparison) | hertz | hooke_hysteresis | walton_braun_peak
young_particle = 3242240.2    # hooke, hertz, hooke_hysteresis: Young's modulus of the pellets [Pa]
young_wall = 1371746.4        # hooke, hertz, hooke_hysteresis: of the walls [Pa]
poisson = 0.3                 # hooke, hertz, hooke_hysteresis
characteristic_velocity = 1.0 # hooke, hooke_hysteresis: LIGGGHTS' v_c [m/s]
max_stiffness_ratio = 2.0     # hooke_hysteresis: k2max/k1 (LIGGGHTS' coefficientMaxElasticStiffness, > 1)
adhesion_stiffness_ratio = 0.0 # hooke_hysteresis: kc/k1 (coefficientAdhesionStiffness)
plasticity_depth = 0.05       # hooke_hysteresis: phi_f (coefficientPlasticityDepth)
peak_force_stiffening = 0.0   # walton_braun_peak: S of K2 = K1/CoR^2 + S F_max [1/m]
rolling = "none"              # rolling resistance as LIGGGHTS' rolling_friction: none | cdt | epsd | epsd2
rolling_friction = 0.0        # mu_r of pellet pairs (LIGGGHTS' coefficientRollingFriction)
rolling_friction_wall = 0.0   # mu_r of pellets on the wall, lid and plate
rolling_damping = 0.0         # eta_r, epsd's dashpot (LIGGGHTS' coefficientRollingViscousDamping)
cohesion = "none"             # none | sjkr | sjkr2 (LIGGGHTS' cohesion, tangential_reduce off) | liquid_bridge
cohesion_energy_density = 0.0      # sjkr, sjkr2: k of pellet pairs [J/m^3] (LIGGGHTS' cohesionEnergyDensity)
cohesion_energy_density_wall = 0.0 # sjkr, sjkr2: k of pellets on the wall, lid and plate [J/m^3]
cohesion_tangential_reduce = 0     # 1: the Coulomb and rolling limits see F_n + F_coh (LIGGGHTS' tangential_reduce on)
bridge_volume = 10.0          # liquid_bridge: volume of one bridge [nL] (Willett's force, Lian's rupture)
surface_tension = 0.072       # liquid_bridge: [N/m] (water)
contact_angle = 0.0           # liquid_bridge: [deg]
liquid_viscosity = 0.0        # liquid_bridge: viscous force's viscosity [Pa s] (0: none; water 0.001)
bridge_min_gap = 0.001        # liquid_bridge: the viscous force's smallest gap [mm]

[size]                         # the pellets' size distribution
distribution = "constant"      # constant (PS) | discrete | normal | lognormal
radii = [2.0]                  # discrete: radii [mm]
mass_fractions = [1.0]         # discrete: mass fractions (LIGGGHTS' particledistribution/discrete weights), normalised
sd = 0.0                       # normal, lognormal: standard deviation of the radius by number [mm], mean PS
truncation = 3.0               # normal, lognormal: cut at +- this many sd (of ln r for lognormal)

[air]                          # drag in still air (Schiller-Naumann), off by default
drag = 0                       # 1: on
density = 1.204                # [kg/m^3]
viscosity = 1.81e-5            # [Pa s]

[geometry]
vessel_diameter = 300.0  # [mm]
lid_height = 240.0       # above the stud tops [mm]
plate = "hatched"        # hatched | flat | stl
plate_stl = ""           # STL file for plate = "stl"
plate_stl_scale = 1.0    # file units to metres
plate_stl_dz = -1.5      # z shift of the file's plate [mm]; -1.5: a floor at z = 0 with 1.5 mm studs has its tops at 0
mesh_contact = "patches" # plate = "stl": patches (one contact per stud or floor patch) | liggghts (LIGGGHTS 3.8's per-triangle rules)
stud = 3.0               # [mm]
groove = 2.0             # [mm]
groove_depth = 1.5       # [mm]
plate_gap = 0.0          # between plate rim and wall [mm]; pellets falling through it are counted as lost
quarter_wedge = 0        # 1: run the 90-degree wedge with rotationally periodic sides (a quarter of the pellets; hatched or flat plate)

[time]
steps_per_quarter_period = 10.0  # of the stiffest mode (unloading K2)
dt = 0.0                         # time step [s] (0: automatic, from steps_per_quarter_period)
skin = -1.0                      # neighbour-list skin [mm]; negative: 1.5 PS (fastest on the REF flow)
skin_frame = 1                   # 1: skin criterion in a frame turning with the torus (fewer rebuilds, same bits); 0: off
settle_s = 0.3
ramp_s = 0.0        # plate speed ramp from rest [s] (0: full speed at once, as the seed implies)
spinup_min_s = 0.8
spinup_max_s = 3.0
average_s = 1.0

[analysis]
cell = 1.0                # poloidal-cut cell [mm]
sample_interval_s = 0.001
breakage_force = 0.28     # Table 1 [N]
vtu_interval_s = 0.1      # VTU particle snapshots during averaging [s] (0: none)
blocks = 10               # averaging blocks for the standard errors of Tables 3-4

[run]
threads = 2
seed = 1
out_dir = "out/run"
restart_every_s = 0.1  # simulated seconds between restart files (0: none)
stop_after_s = 0.0     # stop this invocation after so much simulated time (0: run to the end)
initial_state = ""     # start from this LIGGGHTS dump (id x y z vx vy vz omegax omegay omegaz radius) instead of filling
initial_state_dz = 0.0 # [mm] added to its z (the peer deck's hatched frame: -1.5)
initial_state_radius_tolerance = 0.25 # its radii must be within PS +- this fraction
initial_state_max_overlap = 0.25      # no pellet-pellet or pellet-wall overlap deeper than this fraction of the radius
initial_state_check = "error"         # error | warn: a state that fails these checks stops the run, or runs with a warning

[piv]                      # the wall camera of `spheronizer piv` (section 3.3)
sector_centre_deg = 0.0    # centre of the wall sector seen [deg]
sector_width_deg = 30.0    # its width [deg]
z_max = 60.0               # top of the field of view [mm]
z_split = 6.0              # above it only the first layer is seen [mm]
first_layer_gap = 2.0      # particle surface to wall gap of the first layer [mm]
delta_r = [2.0, 4.0, 8.0]  # below z_split: surface-to-wall gap seen, one curve each [mm]
frame_rate = 2000.0        # camera frames per second [1/s]
mode = "particles"         # particles: each seen particle's velocity; piv: displacement over a frame, windowed
window = 4.0               # PIV interrogation window edge [mm]
bin_width = 0.05           # histogram bin [m/s]
bandwidth = 0.0            # kernel density bandwidth [m/s] (0: Silverman's rule)
)";
}

namespace {

struct Key {
  double lo, hi;  // allowed range, inclusive
  std::function<void(Config&, double)> set_number;
  std::function<double(const Config&)> get_number;
  std::function<dem::Status(Config&, const std::string&)> set_text;  // text keys
  std::function<std::string(const Config&)> get_text;
  std::function<void(Config&, const std::vector<double>&)> set_list = nullptr;  // lists of numbers
  std::function<std::vector<double>(const Config&)> get_list = nullptr;
  /// keys that may be left unset ([pair.*]): whether it was given (an unset one prints as a comment
  /// with the value it follows)
  std::function<bool(const Config&)> given = nullptr;
};

/// The model names of each kind, from the law parts' one list (dem/contact_models.hpp), in code order.
const std::vector<std::string> kModelNames = {
#define DEM_NAME_X(name) #name,
    DEM_CONTACT_MODELS(DEM_NAME_X)};
const std::vector<std::string> kRollingNames = {DEM_ROLLING_MODELS(DEM_NAME_X)};
const std::vector<std::string> kCohesionNames = {DEM_COHESION_MODELS(DEM_NAME_X)};
#undef DEM_NAME_X

/// v's code in names, or -1.
int code_of(const std::vector<std::string>& names, const std::string& v) {
  const auto it = std::find(names.begin(), names.end(), v);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}
std::string one_of(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& a : names) list += (list.empty() ? "" : ", ") + a;
  return list;
}

dem::Status bad(const std::string& key, const std::string& why) {
  return dem::Status::error(dem::StatusCode::invalid_parameter, "key '" + key + "': " + why);
}

const std::map<std::string, Key>& keys() {
  static const std::map<std::string, Key> k = [] {
    std::map<std::string, Key> m;
    auto num = [&](const std::string& name, double lo, double hi, double scale, double Config::*field) {
      m[name] = {lo,
                 hi,
                 [=](Config& c, double v) { c.*field = v * scale; },
                 [=](const Config& c) { return c.*field / scale; },
                 nullptr,
                 nullptr};
    };
    auto choice = [&](const std::string& name, const std::vector<std::string>& names, std::string Config::*field) {
      m[name] = {0,
                 0,
                 nullptr,
                 nullptr,
                 [=](Config& c, const std::string& v) -> dem::Status {
                   if (code_of(names, v) < 0) return bad(name, "'" + v + "' is not one of " + one_of(names));
                   c.*field = v;
                   return dem::Status::success();
                 },
                 [=](const Config& c) { return c.*field; }};
    };
    num("process.ROT", 0.0, 1e5, 1.0, &Config::plate_rpm);
    num("process.LOAD", 1e-3, 1e6, 1e-3, &Config::load_kg);
    num("process.PS", 1e-3, 100.0, 1e-3, &Config::pellet_radius);
    num("process.CoR", 1e-3, 1.0, 1.0, &Config::restitution);
    m["process.ST"] = {1e-6,
                       1e9,
                       [](Config& c, double v) {
                         c.stiffness = 1e3 * v;
                         if (!c.stiffness_wall_given) c.stiffness_wall = c.stiffness;  // the seed: both = ST
                       },
                       [](const Config& c) { return c.stiffness / 1e3; },
                       nullptr,
                       nullptr};
    m["process.ST_wall"] = {1e-6,
                            1e9,
                            [](Config& c, double v) {
                              c.stiffness_wall = 1e3 * v;
                              c.stiffness_wall_given = true;
                            },
                            [](const Config& c) { return c.stiffness_wall / 1e3; },
                            nullptr,
                            nullptr};
    num("process.CoF", 0.0, 100.0, 1.0, &Config::friction);
    num("material.density", 1.0, 1e5, 1.0, &Config::density);
    num("material.damping", 0.0, 10.0, 1.0, &Config::damping_ratio);
    m["geometry.vessel_diameter"] = {1.0,
                                     1e5,
                                     [](Config& c, double v) { c.vessel_radius = 0.5e-3 * v; },
                                     [](const Config& c) { return 2e3 * c.vessel_radius; },
                                     nullptr,
                                     nullptr};
    num("geometry.lid_height", 1.0, 1e5, 1e-3, &Config::lid_height);
    num("geometry.plate_stl_scale", 1e-12, 1e12, 1.0, &Config::plate_stl_scale);
    num("geometry.plate_stl_dz", -1e3, 1e3, 1e-3, &Config::plate_stl_dz);
    num("geometry.stud", 1e-3, 1e3, 1e-3, &Config::stud);
    num("geometry.groove", 1e-3, 1e3, 1e-3, &Config::groove);
    num("geometry.groove_depth", 1e-3, 1e3, 1e-3, &Config::groove_depth);
    num("geometry.plate_gap", 0.0, 1e3, 1e-3, &Config::plate_gap);
    num("time.steps_per_quarter_period", 3.0, 1e4, 1.0, &Config::steps_per_quarter_period);
    num("time.dt", 0.0, 1.0, 1.0, &Config::time_step);
    m["geometry.quarter_wedge"] = {0.0,
                                   1.0,
                                   [](Config& c, double v) { c.quarter_wedge = v >= 0.5; },
                                   [](const Config& c) { return c.quarter_wedge ? 1.0 : 0.0; },
                                   nullptr,
                                   nullptr};
    m["time.skin_frame"] = {0.0,
                            1.0,
                            [](Config& c, double v) { c.skin_frame = v >= 0.5; },
                            [](const Config& c) { return c.skin_frame ? 1.0 : 0.0; },
                            nullptr,
                            nullptr};
    num("material.young_particle", 1.0, 1e12, 1.0, &Config::young_particle);
    num("material.young_wall", 1.0, 1e12, 1.0, &Config::young_wall);
    num("material.poisson", 0.0, 0.4999, 1.0, &Config::poisson);
    num("material.characteristic_velocity", 1e-6, 1e3, 1.0, &Config::characteristic_velocity);
    num("material.max_stiffness_ratio", 1.0 + 1e-9, 1e3, 1.0, &Config::max_stiffness_ratio);
    num("material.adhesion_stiffness_ratio", 0.0, 1e3, 1.0, &Config::adhesion_stiffness_ratio);
    num("material.plasticity_depth", 0.0, 1.0, 1.0, &Config::plasticity_depth);
    num("material.peak_force_stiffening", 0.0, 1e12, 1.0, &Config::peak_force_stiffening);
    num("material.rolling_friction", 0.0, 10.0, 1.0, &Config::rolling_friction);
    num("material.rolling_friction_wall", 0.0, 10.0, 1.0, &Config::rolling_friction_wall);
    num("material.rolling_damping", 0.0, 10.0, 1.0, &Config::rolling_damping);
    num("material.cohesion_energy_density", 0.0, 1e12, 1.0, &Config::cohesion_energy_density);
    num("material.cohesion_energy_density_wall", 0.0, 1e12, 1.0, &Config::cohesion_energy_density_wall);
    m["material.cohesion_tangential_reduce"] = {
        0.0,
        1.0,
        [](Config& c, double v) { c.cohesion_tangential_reduce = v >= 0.5; },
        [](const Config& c) { return c.cohesion_tangential_reduce ? 1.0 : 0.0; },
        nullptr,
        nullptr};
    num("material.bridge_volume", 1e-9, 1e9, 1e-12, &Config::bridge_volume);  // nL
    num("material.surface_tension", 0.0, 10.0, 1.0, &Config::surface_tension);
    num("material.contact_angle", 0.0, 90.0, M_PI / 180.0, &Config::contact_angle);  // deg
    num("material.liquid_viscosity", 0.0, 1e4, 1.0, &Config::liquid_viscosity);
    num("material.bridge_min_gap", 1e-9, 1e3, 1e-3, &Config::bridge_min_gap);  // mm
    choice("material.cohesion", kCohesionNames, &Config::cohesion_model);
    choice("material.rolling", kRollingNames, &Config::rolling_model);
    // the per-pair sections: each key optional, its value when unset the one resolved_law gives
    for (int pi = 0; pi < 3; ++pi) {
      const Pair pair = static_cast<Pair>(pi);
      const std::string prefix = std::string("pair.") + kPairNames[pi] + ".";
      auto pnum = [&](const std::string& name, double lo, double hi, double scale,
                      std::optional<double> PairKeys::*field, double (*resolved)(const dem::ContactLaw&)) {
        m[prefix + name] = {lo,
                            hi,
                            [=](Config& c, double v) { c.pair[pi].*field = v * scale; },
                            [=](const Config& c) { return resolved(resolved_law(c, pair)) / scale; },
                            nullptr,
                            nullptr,
                            nullptr,
                            nullptr,
                            [=](const Config& c) { return (c.pair[pi].*field).has_value(); }};
      };
      auto ptext = [&](const std::string& name, const std::vector<std::string>& allowed,
                       std::optional<std::string> PairKeys::*field, std::string (*resolved)(const dem::ContactLaw&)) {
        const std::string key = prefix + name;
        m[key] = {0,
                  0,
                  nullptr,
                  nullptr,
                  [=](Config& c, const std::string& v) -> dem::Status {
                    if (code_of(allowed, v) < 0) return bad(key, "'" + v + "' is not one of " + one_of(allowed));
                    c.pair[pi].*field = v;
                    return dem::Status::success();
                  },
                  [=](const Config& c) { return resolved(resolved_law(c, pair)); },
                  nullptr,
                  nullptr,
                  [=](const Config& c) { return (c.pair[pi].*field).has_value(); }};
      };
      using L = const dem::ContactLaw&;
      ptext("model", kModelNames, &PairKeys::model, [](L l) { return kModelNames[static_cast<int>(l.model)]; });
      pnum("ST", 1e-6, 1e9, 1e3, &PairKeys::stiffness, [](L l) { return l.k_load; });  // N/mm
      pnum("CoR", 1e-3, 1.0, 1.0, &PairKeys::restitution, [](L l) { return l.restitution; });
      pnum("CoF", 0.0, 100.0, 1.0, &PairKeys::friction, [](L l) { return l.friction; });
      pnum("damping", 0.0, 10.0, 1.0, &PairKeys::damping, [](L l) { return l.normal_damping_ratio; });
      pnum("young_modulus", 1.0, 1e12, 1.0, &PairKeys::young_modulus, [](L l) { return l.young_modulus; });
      m[prefix + "young_modulus"].get_number = [=](const Config& c) {  // what hooke would take, whatever the model
        Config h = c;
        h.pair[pi].model = "hooke";
        return resolved_law(h, pair).young_modulus;
      };
      pnum("max_stiffness_ratio", 1.0 + 1e-9, 1e3, 1.0, &PairKeys::max_stiffness_ratio,
           [](L l) { return l.max_stiffness_ratio; });
      pnum("adhesion_stiffness_ratio", 0.0, 1e3, 1.0, &PairKeys::adhesion_stiffness_ratio,
           [](L l) { return l.adhesion_stiffness_ratio; });
      pnum("plasticity_depth", 0.0, 1.0, 1.0, &PairKeys::plasticity_depth, [](L l) { return l.plasticity_depth; });
      pnum("peak_force_stiffening", 0.0, 1e12, 1.0, &PairKeys::peak_force_stiffening,
           [](L l) { return l.peak_force_stiffening; });
      ptext("rolling", kRollingNames, &PairKeys::rolling,
            [](L l) { return kRollingNames[static_cast<int>(l.rolling)]; });
      pnum("rolling_friction", 0.0, 10.0, 1.0, &PairKeys::rolling_friction, [](L l) { return l.rolling_friction; });
      pnum("rolling_damping", 0.0, 10.0, 1.0, &PairKeys::rolling_damping, [](L l) { return l.rolling_damping; });
      ptext("cohesion", kCohesionNames, &PairKeys::cohesion,
            [](L l) { return kCohesionNames[static_cast<int>(l.cohesion)]; });
      pnum("cohesion_energy_density", 0.0, 1e12, 1.0, &PairKeys::cohesion_energy_density,
           [](L l) { return l.cohesion_energy_density; });
      pnum("cohesion_tangential_reduce", 0.0, 1.0, 1.0, &PairKeys::cohesion_tangential_reduce,
           [](L l) { return l.cohesion_tangential_reduce ? 1.0 : 0.0; });
      pnum("bridge_volume", 1e-9, 1e9, 1e-12, &PairKeys::bridge_volume, [](L l) { return l.bridge_volume; });  // nL
      pnum("surface_tension", 0.0, 10.0, 1.0, &PairKeys::surface_tension, [](L l) { return l.surface_tension; });
      pnum("contact_angle", 0.0, 90.0, M_PI / 180.0, &PairKeys::contact_angle,
           [](L l) { return l.contact_angle; });  // deg
      pnum("liquid_viscosity", 0.0, 1e4, 1.0, &PairKeys::liquid_viscosity, [](L l) { return l.liquid_viscosity; });
      pnum("bridge_min_gap", 1e-9, 1e3, 1e-3, &PairKeys::bridge_min_gap, [](L l) { return l.bridge_min_gap; });  // mm
    }
    num("run.initial_state_dz", -1e3, 1e3, 1e-3, &Config::initial_state_dz);
    num("run.initial_state_radius_tolerance", 0.0, 0.99, 1.0, &Config::initial_state_radius_tolerance);
    num("run.initial_state_max_overlap", 0.0, 1.0, 1.0, &Config::initial_state_max_overlap);
    m["run.initial_state_check"] = {0,
                                    0,
                                    nullptr,
                                    nullptr,
                                    [](Config& c, const std::string& v) -> dem::Status {
                                      if (v != "error" && v != "warn")
                                        return bad("run.initial_state_check", "'" + v + "' is not one of error, warn");
                                      c.initial_state_check = v;
                                      return dem::Status::success();
                                    },
                                    [](const Config& c) { return c.initial_state_check; }};
    choice("material.model", kModelNames, &Config::contact_model);
    m["run.initial_state"] = {0,
                              0,
                              nullptr,
                              nullptr,
                              [](Config& c, const std::string& v) {
                                c.initial_state = v;
                                return dem::Status::success();
                              },
                              [](const Config& c) { return c.initial_state; }};
    num("time.skin", -1.0, 100.0, 1e-3, &Config::skin);
    num("time.settle_s", 0.0, 100.0, 1.0, &Config::settle_s);
    num("time.spinup_min_s", 0.0, 100.0, 1.0, &Config::spinup_min_s);
    num("time.ramp_s", 0.0, 100.0, 1.0, &Config::ramp_s);
    num("time.spinup_max_s", 0.0, 1000.0, 1.0, &Config::spinup_max_s);
    num("time.average_s", 1e-4, 1000.0, 1.0, &Config::average_s);
    num("analysis.cell", 1e-3, 1e3, 1e-3, &Config::cell);
    num("analysis.sample_interval_s", 1e-6, 10.0, 1.0, &Config::sample_interval_s);
    num("analysis.breakage_force", 0.0, 1e6, 1.0, &Config::breakage_force);
    num("analysis.vtu_interval_s", 0.0, 1e3, 1.0, &Config::vtu_interval_s);
    num("run.restart_every_s", 0.0, 1e6, 1.0, &Config::restart_every_s);
    num("run.stop_after_s", 0.0, 1e6, 1.0, &Config::stop_after_s);
    num("piv.sector_centre_deg", -180.0, 180.0, 1.0, &Config::piv_sector_centre_deg);
    num("piv.sector_width_deg", 1e-3, 360.0, 1.0, &Config::piv_sector_width_deg);
    num("piv.z_max", 1e-3, 1e5, 1e-3, &Config::piv_z_max);
    num("piv.z_split", 0.0, 1e5, 1e-3, &Config::piv_z_split);
    num("piv.first_layer_gap", 1e-3, 1e3, 1e-3, &Config::piv_first_layer_gap);
    num("piv.frame_rate", 1.0, 1e7, 1.0, &Config::piv_frame_rate);
    num("piv.window", 1e-2, 1e3, 1e-3, &Config::piv_window);
    num("piv.bin_width", 1e-5, 10.0, 1.0, &Config::piv_bin_width);
    num("piv.bandwidth", 0.0, 10.0, 1.0, &Config::piv_bandwidth);
    auto list_mm = [&](const std::string& name, double lo, double hi, double scale,
                       std::vector<double> Config::*field) {
      m[name] = {lo,
                 hi,
                 nullptr,
                 nullptr,
                 nullptr,
                 nullptr,
                 [=](Config& c, const std::vector<double>& v) {
                   (c.*field).clear();
                   for (double x : v) (c.*field).push_back(scale * x);
                 },
                 [=](const Config& c) {
                   std::vector<double> v;
                   for (double x : c.*field) v.push_back(x / scale);
                   return v;
                 }};
    };
    list_mm("size.radii", 1e-3, 100.0, 1e-3, &Config::size_radii);
    list_mm("size.mass_fractions", 0.0, 1e6, 1.0, &Config::size_mass_fractions);
    static const std::vector<std::string> kSizeKinds = {"constant", "discrete", "normal", "lognormal"};
    choice("size.distribution", kSizeKinds, &Config::size_distribution);
    num("size.sd", 0.0, 100.0, 1e-3, &Config::size_sd);
    num("size.truncation", 0.1, 10.0, 1.0, &Config::size_truncation);
    m["air.drag"] = {0.0,
                     1.0,
                     [](Config& c, double v) { c.air_drag = v >= 0.5; },
                     [](const Config& c) { return c.air_drag ? 1.0 : 0.0; },
                     nullptr,
                     nullptr};
    num("air.density", 1e-6, 1e4, 1.0, &Config::air_density);
    num("air.viscosity", 1e-9, 10.0, 1.0, &Config::air_viscosity);
    m["piv.delta_r"] = {1e-3,
                        1e3,
                        nullptr,
                        nullptr,
                        nullptr,
                        nullptr,
                        [](Config& c, const std::vector<double>& v) {
                          c.piv_delta_r.clear();
                          for (double x : v) c.piv_delta_r.push_back(1e-3 * x);
                        },
                        [](const Config& c) {
                          std::vector<double> v;
                          for (double x : c.piv_delta_r) v.push_back(x / 1e-3);
                          return v;
                        }};
    m["piv.mode"] = {0,
                     0,
                     nullptr,
                     nullptr,
                     [](Config& c, const std::string& v) -> dem::Status {
                       if (v != "particles" && v != "piv")
                         return bad("piv.mode", "'" + v + "' is not one of particles, piv");
                       c.piv_mode = v;
                       return dem::Status::success();
                     },
                     [](const Config& c) { return c.piv_mode; }};
    m["analysis.blocks"] = {2,
                            1000,
                            [](Config& c, double v) { c.blocks = static_cast<int>(v); },
                            [](const Config& c) { return static_cast<double>(c.blocks); },
                            nullptr,
                            nullptr};
    m["run.threads"] = {1,
                        1024,
                        [](Config& c, double v) { c.threads = static_cast<int>(v); },
                        [](const Config& c) { return static_cast<double>(c.threads); },
                        nullptr,
                        nullptr};
    m["run.seed"] = {0,
                     4294967295.0,
                     [](Config& c, double v) { c.seed = static_cast<unsigned>(v); },
                     [](const Config& c) { return static_cast<double>(c.seed); },
                     nullptr,
                     nullptr};
    m["geometry.plate"] = {
        0,
        0,
        nullptr,
        nullptr,
        [](Config& c, const std::string& v) -> dem::Status {
          if (v == "hatched")
            c.plate = PlateKind::hatched;
          else if (v == "flat")
            c.plate = PlateKind::flat;
          else if (v == "stl")
            c.plate = PlateKind::stl;
          else
            return bad("geometry.plate", "'" + v + "' is not one of hatched, flat, stl");
          return dem::Status::success();
        },
        [](const Config& c) -> std::string {
          return c.plate == PlateKind::hatched ? "hatched" : c.plate == PlateKind::flat ? "flat" : "stl";
        }};
    m["geometry.mesh_contact"] = {0,
                                  0,
                                  nullptr,
                                  nullptr,
                                  [](Config& c, const std::string& v) -> dem::Status {
                                    if (v == "patches")
                                      c.mesh_contact = dem::MeshContact::patches;
                                    else if (v == "liggghts")
                                      c.mesh_contact = dem::MeshContact::liggghts;
                                    else
                                      return bad("geometry.mesh_contact",
                                                 "'" + v + "' is not one of patches, liggghts");
                                    return dem::Status::success();
                                  },
                                  [](const Config& c) -> std::string {
                                    return c.mesh_contact == dem::MeshContact::liggghts ? "liggghts" : "patches";
                                  }};
    m["geometry.plate_stl"] = {0,
                               0,
                               nullptr,
                               nullptr,
                               [](Config& c, const std::string& v) {
                                 c.plate_stl = v;
                                 return dem::Status::success();
                               },
                               [](const Config& c) { return c.plate_stl; }};
    m["run.out_dir"] = {0,
                        0,
                        nullptr,
                        nullptr,
                        [](Config& c, const std::string& v) {
                          if (v.empty()) return bad("run.out_dir", "must not be empty");
                          c.out_dir = v;
                          return dem::Status::success();
                        },
                        [](const Config& c) { return c.out_dir; }};
    return m;
  }();
  return k;
}

/// A number of `key` in its range, or the error naming both.
dem::Status in_range(const std::string& key, const Key& k, double v) {
  if (std::isfinite(v) && v >= k.lo && v <= k.hi) return dem::Status::success();
  return bad(key, "value " + dem_tools::shortest_decimal(v) + " is outside the allowed range [" +
                      dem_tools::shortest_decimal(k.lo) + ", " + dem_tools::shortest_decimal(k.hi) + "]");
}

dem::Status set_number(Config& c, const std::string& key, const Key& k, double v) {
  if (dem::Status s = in_range(key, k, v); !s.ok()) return s;
  if ((key == "run.threads" || key == "run.seed" || key == "analysis.blocks" || key == "geometry.quarter_wedge") &&
      v != std::floor(v))
    return bad(key, "must be an integer");
  k.set_number(c, v);
  return dem::Status::success();
}

dem::Status set_list(Config& c, const std::string& key, const Key& k, const std::vector<double>& v) {
  if (v.empty() || v.size() > 16) return bad(key, "needs 1 to 16 values");
  for (double x : v)
    if (dem::Status s = in_range(key, k, x); !s.ok()) return s;
  k.set_list(c, v);
  return dem::Status::success();
}

}  // namespace

dem::ContactLaw resolved_law(const Config& c, Pair p) {
  const PairKeys& k = c.pair[static_cast<int>(p)];
  const bool pellets = p == Pair::particle_particle;
  const std::string model = k.model.value_or(c.contact_model);
  const double e = k.restitution.value_or(c.restitution), mu = k.friction.value_or(c.friction);
  dem::ContactLaw l;
  if (model == "hooke" || model == "hooke_hysteresis" ||
      model == "hertz") {  // LIGGGHTS' laws: Y_eff per pair, as the peer deck
    const double y_other = pellets ? c.young_particle : c.young_wall;
    l = model == "hertz" ? dem::liggghts_hertz_law(c.young_particle, c.poisson, y_other, c.poisson, e, mu)
                         : dem::liggghts_hooke_law(c.young_particle, c.poisson, y_other, c.poisson, e, mu,
                                                   c.characteristic_velocity);
    if (k.young_modulus) {  // G_eff keeps its ratio to Y_eff (one Poisson ratio)
      l.shear_modulus *= *k.young_modulus / l.young_modulus;
      l.young_modulus = *k.young_modulus;
    }
    l.model = model == "hertz"   ? dem::ContactModel::hertz
              : model == "hooke" ? dem::ContactModel::hooke
                                 : dem::ContactModel::hooke_hysteresis;
  } else {
    l.k_load = k.stiffness.value_or(pellets ? c.stiffness : c.stiffness_wall);
    l.restitution = e;
    l.friction = mu;
    l.tangential_stiffness_ratio = 2.0 / 7.0;
    l.normal_damping_ratio = k.damping.value_or(c.damping_ratio);
    l.tangential_damping_ratio = 0.0;
    if (model == "walton_braun_peak") l.model = dem::ContactModel::walton_braun_peak;
  }
  l.max_stiffness_ratio = k.max_stiffness_ratio.value_or(c.max_stiffness_ratio);
  l.adhesion_stiffness_ratio = k.adhesion_stiffness_ratio.value_or(c.adhesion_stiffness_ratio);
  l.plasticity_depth = k.plasticity_depth.value_or(c.plasticity_depth);
  l.peak_force_stiffening = k.peak_force_stiffening.value_or(c.peak_force_stiffening);
  const std::string rolling = k.rolling.value_or(c.rolling_model);
  l.rolling = static_cast<dem::RollingModel>(std::max(0, code_of(kRollingNames, rolling)));  // checked when set
  l.rolling_friction = k.rolling_friction.value_or(pellets ? c.rolling_friction : c.rolling_friction_wall);
  l.rolling_damping = k.rolling_damping.value_or(c.rolling_damping);
  const std::string cohesion = k.cohesion.value_or(c.cohesion_model);
  l.cohesion = static_cast<dem::CohesionModel>(std::max(0, code_of(kCohesionNames, cohesion)));
  l.cohesion_energy_density =
      k.cohesion_energy_density.value_or(pellets ? c.cohesion_energy_density : c.cohesion_energy_density_wall);
  l.cohesion_tangential_reduce =
      k.cohesion_tangential_reduce ? *k.cohesion_tangential_reduce >= 0.5 : c.cohesion_tangential_reduce;
  l.bridge_volume = k.bridge_volume.value_or(c.bridge_volume);
  l.surface_tension = k.surface_tension.value_or(c.surface_tension);
  l.contact_angle = k.contact_angle.value_or(c.contact_angle);
  l.liquid_viscosity = k.liquid_viscosity.value_or(c.liquid_viscosity);
  l.bridge_min_gap = k.bridge_min_gap.value_or(c.bridge_min_gap);
  return l;
}

dem::Status check_config(const Config& c) {
  if (c.spinup_max_s < c.spinup_min_s) return bad("time.spinup_max_s", "must be at least time.spinup_min_s");
  if (c.plate == PlateKind::stl && c.plate_stl.empty()) return bad("geometry.plate_stl", "needed for plate = \"stl\"");
  for (std::size_t i = 1; i < c.piv_delta_r.size(); ++i)
    if (!(c.piv_delta_r[i] > c.piv_delta_r[i - 1])) return bad("piv.delta_r", "must be increasing");
  if (c.quarter_wedge && c.plate == PlateKind::stl)
    return bad("geometry.quarter_wedge",
               "needs plate = \"hatched\" or \"flat\" (a mesh's triangles have no known quarter-turn map)");
  if (c.quarter_wedge && c.piv_sector_width_deg >= 90.0)
    return bad("piv.sector_width_deg",
               "must be below 90 degrees with geometry.quarter_wedge (each pellet is seen once per quarter)");
  if (std::abs(c.piv_sector_centre_deg) + 0.5 * c.piv_sector_width_deg > 180.0)
    return bad("piv.sector_width_deg", "the sector must lie within [-180, 180] degrees around piv.sector_centre_deg");
  if (c.piv_z_split > c.piv_z_max) return bad("piv.z_split", "must not be above piv.z_max");
  if (4 * c.pellet_radius >= c.vessel_radius)
    return bad("process.PS", "the pellets must be far smaller than the vessel");
  if (dem::Status s = check_size_distribution(c); !s.ok()) return s;
  if (4 * RadiusDistribution(c).r_max() >= c.vessel_radius)
    return bad(c.size_distribution == "discrete" ? "size.radii" : "size.sd",
               "the pellets must be far smaller than the vessel");
  return dem::Status::success();
}

namespace {
/// TOML's basic string: quotes, backslashes and control characters escaped.
std::string toml_quoted(const std::string& v) {
  std::string out = "\"";
  for (unsigned char ch : v) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += static_cast<char>(ch);
    } else if (ch < 0x20 || ch == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", ch);
      out += buf;
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out + "\"";
}

/// Whether `v` is UTF-8 (TOML files are; a --set value must be too, to be written back).
bool valid_utf8(const std::string& v) {
  for (std::size_t i = 0; i < v.size();) {
    const unsigned char c = static_cast<unsigned char>(v[i]);
    const int n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xe ? 2 : (c >> 3) == 0x1e ? 3 : -1;
    if (n < 0 || i + n >= v.size() + (n == 0 ? 1 : 0)) return false;
    std::uint32_t cp = n == 0 ? c : c & (0x3fu >> n);
    for (int k = 1; k <= n; ++k) {
      const unsigned char d = static_cast<unsigned char>(v[i + k]);
      if ((d >> 6) != 0x2) return false;
      cp = (cp << 6) | (d & 0x3fu);
    }
    // the shortest form, no surrogates, at most U+10FFFF: what a TOML reader accepts
    static constexpr std::uint32_t kLeast[4] = {0, 0x80, 0x800, 0x10000};
    if (cp < kLeast[n] || (cp >= 0xd800 && cp <= 0xdfff) || cp > 0x10ffff) return false;
    i += static_cast<std::size_t>(n) + 1;
  }
  return true;
}

/// A key's value as TOML writes it: a shortest decimal, a list of them, or an escaped string.
std::string value_text(const Key& k, const Config& c) {
  if (k.get_number) return dem_tools::shortest_decimal(k.get_number(c));
  if (!k.get_list) return toml_quoted(k.get_text(c));
  std::string out = "[";
  for (double x : k.get_list(c)) out += (out.size() > 1 ? ", " : "") + dem_tools::shortest_decimal(x);
  return out + "]";
}

/// A path named in a file, relative to that file's folder.
std::string relative_to(const std::string& base_dir, const std::string& path) {
  if (base_dir.empty() || path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}
}  // namespace

dem::Status apply_toml(Config& c, const std::string& text, const std::string& origin, const std::string& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << origin << ":" << e.source().begin.line << ": " << e.description();
    return dem::Status::error(dem::StatusCode::invalid_parameter, m.str());
  }
  // every value with its dotted key: [section] name, or [pair.<surface>] name (a table in a table)
  std::vector<std::pair<std::string, const toml::node*>> entries;
  for (const auto& [section, node] : root) {
    const std::string s(section.str());
    const toml::table* t = node.as_table();
    if (!t) return bad(s, "expected a [" + s + "] table");
    for (const auto& [name, value] : *t) {
      const std::string key = s + "." + std::string(name.str());
      if (const toml::table* inner = value.as_table(); inner && s == "pair") {
        for (const auto& [inner_name, inner_value] : *inner)
          entries.emplace_back(key + "." + std::string(inner_name.str()), &inner_value);
      } else {
        entries.emplace_back(key, &value);
      }
    }
  }
  {
    for (const auto& [key, node] : entries) {
      const toml::node& value = *node;
      const auto it = keys().find(key);
      if (it == keys().end()) return bad(key, "unknown key (in " + origin + ")");
      const Key& k = it->second;
      if (k.set_list) {
        const toml::array* a = value.as_array();
        if (!a) return bad(key, "must be a list of numbers, e.g. [2.0, 4.0]");
        std::vector<double> list;
        for (const toml::node& x : *a) {
          const std::optional<double> v = x.value<double>();
          if (!v) return bad(key, "must be a list of numbers, e.g. [2.0, 4.0]");
          list.push_back(*v);
        }
        if (dem::Status st = set_list(c, key, k, list); !st.ok()) return st;
      } else if (k.set_number) {
        const std::optional<double> v = value.value<double>();
        if (!v) return bad(key, "must be a number");
        if (dem::Status st = set_number(c, key, k, *v); !st.ok()) return st;
      } else {
        const std::optional<std::string> v = value.value<std::string>();
        if (!v) return bad(key, "must be a string");
        const bool is_path = key == "geometry.plate_stl" || key == "run.initial_state";
        if (dem::Status st = k.set_text(c, is_path ? relative_to(base_dir, *v) : *v); !st.ok()) return st;
      }
    }
  }
  return dem::Status::success();
}

dem::Status apply_toml_file(Config& c, const std::string& path) {
  std::string text;
  if (const std::string why = dem_tools::read_whole_file(path, text); !why.empty())
    return dem::Status::error(dem::StatusCode::invalid_parameter, "config '" + path + "': " + why);
  return apply_toml(c, text, path, std::filesystem::path(path).parent_path().string());
}

dem::Status apply_set(Config& c, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) return bad(assignment, "--set needs KEY=VALUE");
  std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  static const std::map<std::string, std::string> short_names = {
      {"ROT", "process.ROT"},          {"LOAD", "process.LOAD"},  {"PS", "process.PS"},
      {"CoR", "process.CoR"},          {"ST", "process.ST"},      {"CoF", "process.CoF"},
      {"average_s", "time.average_s"}, {"threads", "run.threads"}};
  if (const auto s = short_names.find(key); s != short_names.end()) key = s->second;
  const auto it = keys().find(key);
  if (it == keys().end()) return bad(key, "unknown key");
  if (it->second.set_list) {  // KEY=a,b,c
    std::vector<double> list;
    std::stringstream items(value);
    for (std::string item; std::getline(items, item, ',');) {
      char* end = nullptr;
      const double v = std::strtod(item.c_str(), &end);
      if (item.empty() || *end != '\0') return bad(key, "'" + value + "' is not a comma-separated list of numbers");
      list.push_back(v);
    }
    if (dem::Status st = set_list(c, key, it->second, list); !st.ok()) return st;
  } else if (it->second.set_number) {
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0') return bad(key, "'" + value + "' is not a number");
    if (dem::Status st = set_number(c, key, it->second, v); !st.ok()) return st;
  } else if (!valid_utf8(value)) {
    return bad(key, "the value is not valid UTF-8");
  } else if (dem::Status st = it->second.set_text(c, value); !st.ok()) {
    return st;
  }
  return dem::Status::success();
}

std::string to_toml(const Config& c, bool with_run_environment) {
  std::ostringstream out;
  std::string section;
  for (const auto& [key, k] : keys()) {
    const std::string s = key.substr(0, key.rfind('.')), name = key.substr(key.rfind('.') + 1);
    if (!with_run_environment &&
        (key == "run.threads" || key == "run.out_dir" || key == "run.restart_every_s" || key == "run.stop_after_s"))
      continue;
    if (s != section) out << (section.empty() ? "" : "\n") << "[" << (section = s) << "]\n";
    if (key == "process.ST_wall" && !c.stiffness_wall_given) {  // it follows ST: printed so, so it still does
      out << "# ST_wall follows ST (give it to set the particle-wall stiffness alone)\n";
      continue;
    }
    if (k.given && !k.given(c)) {  // it follows [process] and [material]: printed so, so it still does
      out << "# " << name << " = " << value_text(k, c) << "  (follows [process] / [material])\n";
      continue;
    }
    out << name << " = " << value_text(k, c) << "\n";
  }
  return out.str();
}

const std::vector<std::string>& keys_free_on_continuation() {
  static const std::vector<std::string> k = {
      "run.threads",    "run.out_dir", "run.restart_every_s", "run.stop_after_s",
      "time.average_s", "time.skin",   "time.skin_frame",     "analysis.vtu_interval_s"};
  return k;
}

std::vector<std::string> differing_keys(const Config& restart, const Config& now) {
  std::vector<std::string> out;
  const auto& free = keys_free_on_continuation();
  for (const auto& [key, k] : keys()) {
    if (std::find(free.begin(), free.end(), key) != free.end()) continue;
    const std::string a = value_text(k, restart), b = value_text(k, now);
    if (a != b) out.push_back(key + ": " + a + " (restart) vs " + b + " (now)");
  }
  return out;
}

}  // namespace spheronizer
