// World and material definitions: plain aggregates, SI units.
#pragma once
#include <cstdint>
#include <functional>
#include <string_view>

#include "dem/ids.hpp"

namespace dem {

enum class LogLevel { info, warning };

/// Which implementation of the contact and particle passes runs. `automatic` takes the
/// environment variable DEM_ISA (reference | sse2 | avx2 | avx512) if set, else the best path
/// the CPU supports; an explicit choice is clamped to what the CPU supports. `reference` is the
/// plain scalar oracle; every path gives the same bits.
enum class KernelPath { automatic, reference, sse2, avx2, avx512 };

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
  /// rebuilt when a particle has moved more than skin/2. 0 means rebuild every step (a per-step
  /// sorted-cell sweep). Negative = automatic (0.5 * smallest radius).
  double skin = -1.0;
  /// Extra search range beyond touching [m] for laws that act at a distance (liquid bridges).
  double interaction_range = 0.0;
  int thread_count = 1;  ///< worker threads; clamped to the machine's parallelism; >= 1
  KernelPath kernel_path = KernelPath::automatic;
  /// Called for warnings (e.g. a coarse time step). The library never prints by itself.
  std::function<void(LogLevel, std::string_view)> log;
};

/// Contact law parameters of one material pair: the seed's Walton-Braun model (eq. 3-4) with a
/// viscous term, a Cundall-Strack tangential spring and Coulomb friction.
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
};

struct MaterialDef {
  double density = 1500.0;  ///< [kg/m^3]; (0, 1e5]
  ContactLaw contact;       ///< law for contacts of this material with itself
};

}  // namespace dem
