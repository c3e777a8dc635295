// World and material definitions: plain aggregates, SI units.
#pragma once
#include <cstdint>
#include <functional>
#include <string_view>

#include "dem/contact_models.hpp"
#include "dem/ids.hpp"

namespace dem {

enum class LogLevel { info, warning };

/// Which implementation of the contact and particle passes runs. `automatic` takes the
/// environment variable DEM_ISA (reference | sse2 | avx2 | avx512) if set and not empty, else the
/// best path the CPU supports; an explicit choice wins over DEM_ISA; either is clamped to what
/// the CPU supports (World::kernel_path_name() says which runs). Another DEM_ISA value makes
/// World::create fail with invalid_parameter naming it. `reference` is the plain scalar oracle;
/// every path gives the same bits.
enum class KernelPath { automatic, reference, sse2, avx2, avx512 };

/// Air drag on every particle in still air (Schiller & Naumann 1933), on its centre's velocity v
/// (the half-step velocity the contact laws see), d = 2 r, Re = rho_air |v| d / mu_air:
///   Re <= 1000: F = -3 pi mu_air d v (1 + 0.15 Re^0.687)   (C_D = 24/Re (1 + 0.15 Re^0.687))
///   Re > 1000:  F = -1/2 rho_air 0.44 pi r^2 |v| v          (Newton's regime, C_D = 0.44)
/// No buoyancy, no torque. LIGGGHTS 3.8 has no drag without CFD coupling (its `fix addforce` can
/// give this law: bench/peer/laws/restitution/checks/in.drag_addforce).
struct AirDrag {
  bool enabled = false;
  double density = 1.204;      ///< rho_air [kg/m^3] (air at 20 C); (0, 1e4]
  double viscosity = 1.81e-5;  ///< mu_air [Pa s]; (0, 10]
};

struct WorldConfig {
  /// Axis-aligned box that bounds the domain [m]. Particles whose centre leaves it are removed,
  /// counted and reported (World::lost_particles), never silently dropped.
  Vec3 domain_min{-0.5, -0.5, -0.5};
  Vec3 domain_max{0.5, 0.5, 0.5};
  Vec3 gravity{0.0, 0.0, -9.81};  ///< [m/s^2]
  /// Time step [s]. 0 means automatic: the stiffest quarter-period of the materials and the
  /// smallest particle, divided by `steps_per_quarter_period` (resolved at the first advance).
  double time_step = 0.0;
  double steps_per_quarter_period = 10.0;  ///< used only when time_step == 0; allowed [3, 1e6]
  /// Below 3 steps per stiffest quarter-period advance() refuses to run unless this is true.
  bool allow_coarse_time_step = false;
  /// Verlet skin [m]: candidate pairs are kept within r_i + r_j + interaction_range + skin and
  /// rebuilt when the two largest particle displacements since the last rebuild add up to more than
  /// the skin (for a moving wall: the largest displacement and the wall's travel). 0 means rebuild every step (a
  /// per-step sorted-cell sweep). Negative = automatic (0.5 * smallest radius).
  double skin = -1.0;
  /// Skin frame: the symmetry axis of the walls, if they have one (a spheronizer's vessel), as a
  /// point [m] and a direction. A non-zero direction measures each particle's displacement for
  /// the skin criterion in a frame turning about this axis at the rate that best fits the
  /// particles' motion (chosen at every rebuild), so a flow round the axis (a torus) needs fewer
  /// rebuilds. Results do not change by a bit (only when the lists are rebuilt). Every wall must
  /// then be symmetric about the axis: planes and disks normal to it, disks, cylinders and plates
  /// centred on it, translations along it (a wall that is not is refused, naming the parameter).
  /// Zero (default): displacements as they are.
  Vec3 skin_frame_point{0.0, 0.0, 0.0};
  Vec3 skin_frame_axis{0.0, 0.0, 0.0};
  /// Extra search range beyond touching [m] for laws that act at a distance (liquid bridges).
  double interaction_range = 0.0;
  int thread_count = 1;  ///< worker threads; clamped to the machine's parallelism; >= 1
  KernelPath kernel_path = KernelPath::automatic;
  /// New spheres are checked once, before the first step after they were added (see
  /// World::advance_steps): an overlap with another sphere or a wall deeper than this fraction
  /// of the smaller radius (the sphere's own for a wall) is refused, as are centres behind a wall
  /// or outside a cylinder and coincident centres. [0, 1]; 0 refuses any overlap.
  double max_initial_overlap_fraction = 0.5;
  /// Accept such new spheres with one warning per check (through `log` and World::warnings(),
  /// naming the first few) instead of an error. The state is then run as it is: a centre behind
  /// a wall is pushed out by the wall's full overlap.
  bool allow_initial_overlaps = false;
  /// Called for warnings (e.g. a coarse time step). The library never prints by itself.
  std::function<void(LogLevel, std::string_view)> log;
  AirDrag air_drag;  ///< off by default
  /// Quarter wedge: run a vessel that is the same after a quarter turn about the z axis (walls
  /// centred on it: cylinders, planes and disks normal to it, cross-hatched plates; no meshes) as
  /// its wedge x > 0, y >= 0, with rotationally periodic sides (MercuryDPM's
  /// AngledPeriodicBoundary): a particle leaving the wedge comes back turned by 90 degrees with
  /// its contacts' history, and contacts across the sides are made with exact turned images. Add
  /// only the wedge's particles; they are turned into it at the first advance. The domain must hold
  /// the images too (the whole vessel's box will do). Particle ids must stay below 2^30. A particle
  /// closer to the axis than its radius cannot touch its own half-turn image: such contacts are
  /// counted and warned of. Views name an image by its particle: a contact with a particle's own
  /// quarter-turn image has a == b (listed twice in contacts_of). wall_load sums the wedge's
  /// contacts (the whole vessel's axial torque and power are 4x; its x, y force is not a multiple).
  /// Off by default.
  bool quarter_wedge = false;
  /// How far outside the wedge [m] a particle may go before the wedge folds it back (with its
  /// contacts). Folds, unlike rebuilds, change a result's last bits: a continuation keeps every bit
  /// with the same margin. Negative: the skin as resolved at the first advance (then a continuation
  /// needs the same skin too). [-1, 1] m.
  double quarter_wedge_margin = -1.0;
};

/// The normal-tangential model of a contact law. Each material pair has its own (ContactLaw::model):
/// two materials of different models get no mixed law (the first advance refuses the pair, naming
/// it, until set_contact_law gives its law).
// walton_braun: the seed's eq. 3-4 with the viscous term, Cundall-Strack tangential spring.
// hooke: LIGGGHTS 3.8 `model hooke tangential history` with its defaults, for like-for-like
//   comparisons: kn = 16/15 sqrt(R_eff) Y_eff (15 m_eff v_c^2 / (16 sqrt(R_eff) Y_eff))^(1/5) per
//   contact, kt = kn, gamma_n = gamma_t = sqrt(4 m_eff kn / (1 + (pi / ln e)^2)), F_n = kn delta +
//   gamma_n v_approach (not clipped: the dashpot pulls near the end), spring s += v_t dt then
//   projected onto the tangent plane (not rescaled), F_t = -kt s; if |F_t| > mu |F_n| it is scaled
//   to mu |F_n| and s = -F_t / kt (no damping), else F_t -= gamma_t v_t. R_eff = r for a wall.
// hertz: LIGGGHTS 3.8 `model hertz tangential history` (Hertz-Mindlin): kn = 4/3 Y_eff sqrt(R_eff delta),
//   kt = 8 G_eff sqrt(R_eff delta), gamma = -2 sqrt(5/6) beta sqrt(S m_eff) with S = 2 Y_eff
//   sqrt(R_eff delta) (normal) or kt (tangential), beta = ln e / sqrt(ln^2 e + pi^2); the tangential
//   part as hooke's. Needs young_modulus and shear_modulus (liggghts_hertz_law).
// hooke_hysteresis: LIGGGHTS 3.8 `model hooke/hysteresis tangential history` (Luding's law): hooke's
//   kn as k1, unloading along k2 = k1 + (k2max - k1) delta_max / delta*_max up to k2max, adhesion
//   -kc delta (max_stiffness_ratio, adhesion_stiffness_ratio, plasticity_depth; the equations in
//   kernels/laws/normal_hooke_hysteresis.inl). LIGGGHTS has no defaults for the three; ours are its
//   tutorial's k2max/k1 = 2 and phi_f = 0.05, with kc/k1 = 0 (no adhesion unless set).
// walton_braun_peak: the seed's law with K2 = K1/e^2 + S F_max, F_max = K1 delta_max (Walton & Braun
//   1986: the unloading stiffness grows with the peak force; S = peak_force_stiffening).
// (the names: dem/contact_models.hpp)
enum class ContactModel : std::uint8_t {
#define DEM_ENUM_X(name) name,
  DEM_CONTACT_MODELS(DEM_ENUM_X)
#undef DEM_ENUM_X
};

/// Rolling resistance of a contact, as LIGGGHTS 3.8 defines it (`rolling_friction` cdt, epsd,
/// epsd2; kernels/laws/rolling.inl has the equations). A torque of its own against the relative
/// spin w_r = w_a - w_b (a wall: w_a (r - delta/2)/(r - delta), the wall's spin not subtracted),
/// limited by mu_r R* |F_n|, R* = r_a r_b/(r_a + r_b) (a wall: r). Per material pair; mixing a
/// material with `none` gives the other's model (mu_r halved), two different models need a pair law.
// none; cdt: constant directional torque mu_r F_el R* w_r/|w_r| (F_el: F_n without its dashpot),
//   no history, it does not vanish at rest (a resting sphere chatters at ~1e-3 rad/s, as in
//   LIGGGHTS); epsd: elastic-plastic spring-dashpot (Ai et al. 2011): spring kr = 2.25 kn mu_r^2
//   R*^2 on the rolling angle, capped at mu_r R* |F_n|, dashpot C_r = eta_r 2 sqrt(I_r kr) while
//   below the cap; epsd2: as epsd with kr = kt R*^2 and no dashpot (Iwashita & Oda).
enum class RollingModel : std::uint8_t {
#define DEM_ENUM_X(name) name,
  DEM_ROLLING_MODELS(DEM_ENUM_X)
#undef DEM_ENUM_X
};

/// Cohesion of a contact, as LIGGGHTS 3.8 defines it (`cohesion` sjkr, sjkr2, its tangential_reduce
/// as ContactLaw::cohesion_tangential_reduce; kernels/laws/cohesion.inl has the equations): an
/// attractive normal force -k A while the spheres overlap, k the cohesion energy density, A a
/// contact area from the overlap; the Coulomb and rolling limits do not see it unless
/// tangential_reduce is on. The normal force may then be negative (views,
/// statistics). Per material pair; mixing a material with `none` gives the other's model (k halved),
/// two different models need a pair law.
// none; sjkr: A = pi a^2, a the radius of the spheres' intersection circle (a wall: pi (2 r delta
//   - delta^2)); sjkr2: A = 4 pi R* delta (a wall: 2 pi r delta, as LIGGGHTS'); liquid_bridge
//   (kernels/laws/liquid_bridge.inl): formed at touch, held until the gap exceeds Lian's rupture
//   distance (1 + theta/2) V^(1/3); Willett et al.'s (2000) closed-form capillary force -4 pi R*
//   gamma cos(theta) / (1 + 2.1 S+ + 10 S+^2), S+ = (S/2) sqrt(2 R* / V), and an optional viscous
//   force 6 pi eta R*^2 v_n / max(S, bridge_min_gap). Between pellets and on every wall (a hatched
//   plate's stud or floor, a mesh's patch: held across the gap as on an analytic wall).
enum class CohesionModel : std::uint8_t {
#define DEM_ENUM_X(name) name,
  DEM_COHESION_MODELS(DEM_ENUM_X)
#undef DEM_ENUM_X
};

/// Contact law parameters of one material pair: the seed's Walton-Braun model (eq. 3-4) with a
/// viscous term, a Cundall-Strack tangential spring and Coulomb friction (or, with
/// model = hooke, LIGGGHTS' linear spring-dashpot: k_load, the stiffness ratio and the damping
/// ratios are then unused; young_modulus, restitution and friction define it).
struct ContactLaw {
  double k_load = 800.0;      ///< K1, loading stiffness [N/m]; (0, 1e12]
  double restitution = 0.25;  ///< e of eq. 4; K2 = K1/e^2; (0, 1]
  double friction = 1.0;      ///< Coulomb coefficient mu [-]; [0, 100]
  /// kt / K1 [-]; (0, 100]. Default 2/7: the tangential-rotational mode of a sphere then has the
  /// loading branch's frequency (sqrt(3.5 kt / m_eff) = sqrt(K1 / m_eff)).
  double tangential_stiffness_ratio = 2.0 / 7.0;
  /// zeta of the viscous term F_d = -2 zeta sqrt(m_eff K) v_n [-]; [0, 10]. Default 0: the
  /// restitution is then exactly eq. 4's e.
  double normal_damping_ratio = 0.0;
  /// zeta_t of the tangential dashpot -2 zeta_t sqrt(m_eff kt) v_t [-]; [0, 10]. Default 0.
  double tangential_damping_ratio = 0.0;
  ContactModel model = ContactModel::walton_braun;
  /// hooke: Y_eff = 1 / ((1 - nu_i^2)/Y_i + (1 - nu_j^2)/Y_j) [Pa]; (0, 1e12]
  double young_modulus = 0.0;
  /// hooke: LIGGGHTS' characteristicVelocity v_c [m/s] (a constant of its stiffness formula); (0, 1e3]
  double characteristic_velocity = 1.0;
  /// hertz: G_eff = 1 / (2 (2 - nu_i)(1 + nu_i)/Y_i + 2 (2 - nu_j)(1 + nu_j)/Y_j) [Pa]; (0, 1e12]
  double shear_modulus = 0.0;
  RollingModel rolling = RollingModel::none;
  CohesionModel cohesion = CohesionModel::none;
  /// LIGGGHTS' `tangential_reduce`: true, the Coulomb limit and the rolling limit see the normal
  /// force with the cohesion force, |F_n + F_coh|; false (LIGGGHTS' default), F_n alone
  bool cohesion_tangential_reduce = false;
  // the parts' parameters (rolling_friction, rolling_damping, cohesion_energy_density,
  // bridge_volume, surface_tension, contact_angle, liquid_viscosity, bridge_min_gap): their
  // meaning, unit, default and range in dem/contact_models.hpp (DEM_PART_PARAMETERS)
#define DEM_PARAMETER_X(name, initial, lo, lo_closed, hi, hi_closed, what) double name = initial;
  DEM_PART_PARAMETERS(DEM_PARAMETER_X)
#undef DEM_PARAMETER_X
};

/// LIGGGHTS' hooke law between materials i and j (Young's moduli [Pa], Poisson ratios), with
/// its coefficientRestitution e and coefficientFriction mu.
ContactLaw liggghts_hooke_law(double young_i, double poisson_i, double young_j, double poisson_j, double restitution,
                              double friction, double characteristic_velocity = 1.0);

/// LIGGGHTS' hertz law between materials i and j (Young's moduli [Pa], Poisson ratios), with its
/// coefficientRestitution e and coefficientFriction mu: Y_eff as liggghts_hooke_law's, G_eff above.
ContactLaw liggghts_hertz_law(double young_i, double poisson_i, double young_j, double poisson_j, double restitution,
                              double friction);

struct MaterialDef {
  double density = 1500.0;  ///< [kg/m^3]; (0, 1e5]
  ContactLaw contact;       ///< law for contacts of this material with itself
};

}  // namespace dem
