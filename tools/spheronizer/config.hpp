// The spheronizer case: every parameter of the seed's Table 2 under its own name and unit (ROT rpm,
// LOAD g, PS mm, CoR, ST N/mm, CoF), plus geometry, material, time and analysis. Read from TOML
// over the embedded REF case; a file or --set may give any subset of keys. SI inside.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <dem/config.hpp>
#include <dem/status.hpp>
#include <dem/walls.hpp>

namespace spheronizer {

enum class PlateKind { hatched, flat, stl };

/// The surfaces a pellet meets, each with a contact law of its own: `[pair.particle_particle]`,
/// `[pair.particle_wall]` (the bowl's wall and the lid) and `[pair.particle_plate]` in the file.
enum class Pair { particle_particle, particle_wall, particle_plate };
inline constexpr const char* kPairNames[3] = {"particle_particle", "particle_wall", "particle_plate"};

/// One pair section's keys, SI; a key left unset follows the [process] and [material] keys (the
/// mapping is resolved_law's), so a file of today's keys keeps its meaning.
struct PairKeys {
  std::optional<std::string> model, rolling, cohesion;
  std::optional<double> stiffness;      ///< ST, K1 [N/m] (N/mm in the file)
  std::optional<double> restitution;    ///< CoR
  std::optional<double> friction;       ///< CoF
  std::optional<double> damping;        ///< zeta of the viscous term
  std::optional<double> young_modulus;  ///< hooke: the pair's effective Y [Pa]
  std::optional<double> rolling_friction, rolling_damping, cohesion_energy_density;
  std::optional<double> max_stiffness_ratio, adhesion_stiffness_ratio, plasticity_depth;  ///< hooke_hysteresis
  std::optional<double> peak_force_stiffening;                                            ///< walton_braun_peak [1/m]
  std::optional<double> cohesion_tangential_reduce;                                       ///< 0 or 1
  std::optional<double> bridge_volume, surface_tension, contact_angle, liquid_viscosity, bridge_min_gap;
};

struct Config {
  // process and pellets (seed Table 2), SI
  double plate_rpm = 1000.0;          ///< ROT [rpm]
  double load_kg = 0.600;             ///< LOAD [kg] (g in the file)
  double pellet_radius = 0.002;       ///< PS [m] (mm in the file)
  double restitution = 0.25;          ///< CoR, eq. 4
  double stiffness = 800.0;           ///< ST, K1 particle-particle [N/m] (N/mm in the file)
  double stiffness_wall = 800.0;      ///< ST_wall, K1 particle-wall [N/m]; follows ST unless given
  bool stiffness_wall_given = false;  ///< ST_wall was set by a file or --set (else it follows ST)
  double friction = 1.0;              ///< CoF
  double density = 1500.0;            ///< [kg/m^3], not stated by the seed
  double damping_ratio = 0.0;         ///< zeta of the viscous term
  /// contact model: walton_braun (the seed's) or hooke (LIGGGHTS' linear spring-dashpot, for the
  /// peer comparison: kn from the Young's moduli below, CoR its dashpot's e, ST unused)
  std::string contact_model = "walton_braun";
  double young_particle = 3242240.2;     ///< hooke [Pa] (the peer deck's, K1 = 800 N/m for r = 2 mm)
  double young_wall = 1371746.4;         ///< hooke [Pa]
  double poisson = 0.3;                  ///< hooke
  double characteristic_velocity = 1.0;  ///< hooke, LIGGGHTS' v_c [m/s]
  /// hooke_hysteresis (LIGGGHTS' coefficientMaxElasticStiffness, coefficientAdhesionStiffness,
  /// coefficientPlasticityDepth) and walton_braun_peak's S [1/m]
  double max_stiffness_ratio = 2.0, adhesion_stiffness_ratio = 0.0, plasticity_depth = 0.05;
  double peak_force_stiffening = 0.0;
  /// rolling resistance (LIGGGHTS' rolling_friction): none | cdt | epsd | epsd2, mu_r of the
  /// pellet pairs and of the pellets on the walls and plate, eta_r (epsd's dashpot)
  std::string rolling_model = "none";
  double rolling_friction = 0.0, rolling_friction_wall = 0.0, rolling_damping = 0.0;
  /// cohesion (LIGGGHTS' cohesion): none | sjkr | sjkr2, k of the pellet pairs and of the pellets
  /// on the walls and plate [J/m^3]
  std::string cohesion_model = "none";
  double cohesion_energy_density = 0.0, cohesion_energy_density_wall = 0.0;
  bool cohesion_tangential_reduce = false;  ///< LIGGGHTS' tangential_reduce: the caps see F_n + F_coh
  /// liquid bridges (cohesion = liquid_bridge), SI: volume [m^3], surface tension [N/m], contact
  /// angle [rad], viscosity [Pa s], the viscous term's smallest gap [m]
  double bridge_volume = 1e-11, surface_tension = 0.072, contact_angle = 0.0, liquid_viscosity = 0.0,
         bridge_min_gap = 1e-6;
  /// the pellets' sizes ([size], size_distribution.hpp): constant (PS) | discrete (radii with mass
  /// fractions, as LIGGGHTS' particledistribution/discrete) | normal | lognormal (by number, mean PS,
  /// standard deviation size_sd, cut at +- size_truncation sd)
  std::string size_distribution = "constant";
  std::vector<double> size_radii = {0.002};         ///< discrete [m] (mm in the file)
  std::vector<double> size_mass_fractions = {1.0};  ///< discrete, normalised
  double size_sd = 0.0;                             ///< [m] (mm in the file)
  double size_truncation = 3.0;                     ///< [sd]
  /// air drag (Schiller-Naumann, dem::AirDrag) on the pellets: off by default
  bool air_drag = false;
  double air_density = 1.204, air_viscosity = 1.81e-5;  ///< [kg/m^3], [Pa s]
  /// per pair: what [pair.*] gives over the keys above (index: Pair)
  PairKeys pair[3];
  // geometry
  double vessel_radius = 0.150;  ///< [m]
  double lid_height = 0.240;     ///< above the stud tops [m]
  PlateKind plate = PlateKind::hatched;
  std::string plate_stl;  ///< for plate = "stl" (metres, or set plate_stl_scale)
  double plate_stl_scale = 1.0;
  /// z shift of the file's plate [m]: the default puts the stud tops of a file with its groove floor
  /// at z = 0 and 1.5 mm studs (tools/make_plate_stl.py, the peer deck) at z = 0, as the analytic plate's
  double plate_stl_dz = -0.0015;
  /// how the STL plate's triangles become contacts (dem::MeshContact): one per stud or floor patch,
  /// or LIGGGHTS 3.8's one per triangle with its edge and corner rules
  dem::MeshContact mesh_contact = dem::MeshContact::patches;
  double stud = 0.003, groove = 0.002, groove_depth = 0.0015;  ///< [m]
  double plate_gap = 0.0;  ///< between plate rim and wall [m]; pellets falling through are lost
  // time
  double steps_per_quarter_period = 10.0;
  double time_step = 0.0;  ///< [s]; 0: automatic (steps_per_quarter_period)
  double skin = -1.0;      ///< neighbour-list skin [m]; negative: 1.5 r_p (fastest on the REF flow)
  /// the skin criterion in a frame turning with the torus about the vessel axis (fewer rebuilds,
  /// the same results to the bit; WorldConfig::skin_frame_axis); false: displacements as they are
  bool skin_frame = true;
  /// the 90-degree wedge x > 0, y >= 0 with rotationally periodic sides (WorldConfig::quarter_wedge):
  /// a quarter of the pellets; the plate's drive is reported for the whole plate (x 4), the camera
  /// sees each pellet's four quarter-turn copies; hatched or flat plate only
  bool quarter_wedge = false;
  double settle_s = 0.3;      ///< settling on the static plate [s]
  double ramp_s = 0.0;        ///< plate speed ramp from rest [s]; 0: full speed at once (the seed)
  double spinup_min_s = 0.8;  ///< the seed: steady after about 0.8 s
  double spinup_max_s = 3.0;
  double average_s = 1.0;  ///< averaging window [s]
  // analysis and run
  double cell = 0.001;               ///< poloidal-cut cell [m]
  double sample_interval_s = 0.001;  ///< how often particles are sampled for fields [s]
  double breakage_force = 0.28;      ///< Table 1 [N]
  double vtu_interval_s = 0.1;       ///< particle snapshots during averaging [s]; 0: none
  int blocks = 10;                   ///< averaging blocks for the standard errors
  int threads = 2;
  unsigned seed = 1;
  std::string out_dir = "out/run";
  double restart_every_s = 0.1;  ///< write out_dir/restart.bin every this much simulated time; 0: never
  double stop_after_s = 0.0;     ///< stop after this much simulated time in this invocation; 0: run to the end
  std::string restart_from;      ///< continue from this restart file (--restart)
  /// start from this particle state (a LIGGGHTS dump: id x y z vx vy vz omegax omegay omegaz
  /// radius) instead of filling; positions shifted by initial_state_dz
  std::string initial_state;
  double initial_state_dz = 0.0;  ///< [m] (the peer deck's hatched frame: -1.5 mm)
  /// checks of a loaded state before the first step: radii within PS +- this fraction, no pair or
  /// wall overlap deeper than initial_state_max_overlap of the (smaller) radius
  double initial_state_radius_tolerance = 0.25;
  double initial_state_max_overlap = 0.25;
  std::string initial_state_check = "error";  ///< error | warn (run a state that fails the checks anyway)
  // the wall camera of the PIV comparison (section 3.3; used by `spheronizer piv`)
  double piv_sector_centre_deg = 0.0;                       ///< centre of the wall sector seen [deg]
  double piv_sector_width_deg = 30.0;                       ///< its angular width [deg]
  double piv_z_max = 0.060;                                 ///< top of the field of view above the stud tops [m]
  double piv_z_split = 0.006;                               ///< above: first layer only [m]
  double piv_first_layer_gap = 0.002;                       ///< surface-to-wall gap of the first layer [m]
  std::vector<double> piv_delta_r = {0.002, 0.004, 0.008};  ///< below z_split, one curve each [m]
  double piv_frame_rate = 2000.0;                           ///< camera frames per second [1/s]
  std::string piv_mode = "particles";                       ///< particles (each particle's velocity) | piv (windows)
  double piv_window = 0.004;                                ///< PIV interrogation window edge [m]
  double piv_bin_width = 0.05;                              ///< histogram bin [m/s]
  double piv_bandwidth = 0.0;                               ///< kernel density bandwidth [m/s]; 0: Silverman's rule
};

/// The contact law of a pellet with `p`: each [pair.*] key given, else the [process] and
/// [material] keys: model <- material.model; ST <- process.ST (particle_particle) or
/// process.ST_wall (wall, plate; it follows ST unless given); CoR, CoF <- process.CoR, CoF;
/// damping <- material.damping; young_modulus <- Y_eff of material.young_particle with itself
/// (particle_particle) or with material.young_wall (wall, plate), both with material.poisson;
/// rolling, rolling_damping, cohesion_tangential_reduce <- material's; rolling_friction <- material.rolling_friction or
/// rolling_friction_wall; cohesion <- material.cohesion; cohesion_energy_density <- material's or
/// its _wall; the liquid bridge's keys <- material's. The hooke law takes material.characteristic_velocity.
dem::ContactLaw resolved_law(const Config& c, Pair p);

/// The REF case of the seed as TOML (the embedded default).
const char* ref_toml();

/// Applies TOML text over `c`. Unknown keys and out-of-range values are errors naming the key.
/// Relative paths in the text (geometry.plate_stl, run.initial_state) are taken relative to
/// `base_dir` (the folder of the file that names them; empty: the working directory). The
/// configuration as a whole is checked by check_config once every layer is applied.
dem::Status apply_toml(Config& c, const std::string& text, const std::string& origin, const std::string& base_dir = "");
/// Reads a TOML file (an error names it if it cannot be read or is a folder) and applies it,
/// its relative paths taken relative to the file's folder.
dem::Status apply_toml_file(Config& c, const std::string& path);
/// Applies KEY=VALUE (KEY as in the file, e.g. ROT, LOAD, time.average_s; short names ROT, LOAD,
/// PS, CoR, ST, CoF, average_s, threads work too). ST sets ST_wall too unless ST_wall was given,
/// whichever way ST is named (ST, process.ST, or a file's ST).
dem::Status apply_set(Config& c, const std::string& assignment);
/// Checks the keys against each other (plate = "stl" needs plate_stl, spinup_max_s >= spinup_min_s,
/// ...): once, after all files and --set values, so that their order does not matter.
dem::Status check_config(const Config& c);
/// Keys that may differ between a restart file and the run that continues it (they cannot change
/// the dynamics: threads, output, restart cadence, the averaging length, the skin, snapshots).
const std::vector<std::string>& keys_free_on_continuation();
/// The keys whose values differ between two configurations (as printed by to_toml), with both
/// values: "process.LOAD: 600 (restart) vs 300 (now)"; the free keys are left out.
std::vector<std::string> differing_keys(const Config& restart, const Config& now);
/// The resolved configuration as TOML (round-trips through apply_toml). Without the run
/// environment, the keys that cannot change a result are left out (threads, output folder,
/// restart cadence), so that a continued run's summary equals the uninterrupted one's.
std::string to_toml(const Config& c, bool with_run_environment = true);

}  // namespace spheronizer
