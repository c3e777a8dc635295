// Plain data handed from the core to the passes: raw pointers only (no std:: templates are
// instantiated in the per-ISA files, so no inline function can leak between ISAs at link time).
#pragma once
#include <cstddef>
#include <cstdint>

namespace dem::kernels {

/// One material pair's contact law, precomputed on the scalar side (sqrt and 1/e^2 done once).
/// Nine doubles, gathered by field in the wide passes.
struct LawRecord {
  double k_load, k_unload, plastic_fraction;
  double damping_load, damping_unload;
  double k_tangential, inv_k_tangential, damping_tangential;
  double friction;
};
inline constexpr std::size_t kLawFields = 9;

struct ParticleColumns {
  const double *pos_x, *pos_y, *pos_z, *vel_x, *vel_y, *vel_z, *omega_x, *omega_y, *omega_z;
  const double *radius, *mass;
};

/// The slot columns (see core/src/contact_slots.hpp for their meaning).
struct SlotColumns {
  const std::uint32_t *a, *b, *law;
  std::uint8_t* active;
  double *overlap_max, *spring_x, *spring_y, *spring_z;
  std::uint64_t* start_step;
  double *max_normal_force, *impact_speed, *work;
  double *overlap, *nx, *ny, *nz, *normal_force;
  double *fa_x, *fa_y, *fa_z, *ta_x, *ta_y, *ta_z, *tb_x, *tb_y, *tb_z, *vr_x, *vr_y, *vr_z;
};

enum class WallKind : std::uint32_t { plane = 0, cylinder = 1, disk = 2 };

/// An analytic wall at the current time: `point` is its reference point (plane point, cylinder
/// base, disk centre) moved by its velocity; `axis` its normal (plane, disk) or axis (cylinder).
struct WallGeometry {
  WallKind kind;
  double point[3];
  double axis[3];
  double radius, height;
  double angular_velocity;  ///< about `axis` [rad/s]
  double velocity[3];       ///< [m/s]
};

/// Filter over slots [begin, end): finds touching slots (overlap > 0), starts and ends contacts.
/// Output lists are preallocated by the caller to (end - begin) entries.
struct FilterArgs {
  ParticleColumns particles;
  SlotColumns slots;
  const WallGeometry* wall;  ///< wall filters: the one wall all slots in range belong to
  std::uint64_t step;
  std::size_t begin, end;
  std::uint32_t* touching;
  std::size_t n_touching;
  std::uint32_t* began;
  std::size_t n_began;
  std::uint32_t* ended;
  std::size_t n_ended;
};

/// Contact law over a list of touching slots.
struct LawArgs {
  ParticleColumns particles;
  SlotColumns slots;
  const LawRecord* laws;
  const WallGeometry* walls;  ///< wall laws: indexed by the slot's b
  double dt;
  const std::uint32_t* list;
  std::size_t count;
};

struct KickArgs {
  double *vel_x, *vel_y, *vel_z, *omega_x, *omega_y, *omega_z;
  const double *force_x, *force_y, *force_z, *torque_x, *torque_y, *torque_z, *inv_mass, *inv_inertia;
  double half_dt;
  std::size_t begin, end;
};

struct DriftArgs {
  double *pos_x, *pos_y, *pos_z;
  const double *vel_x, *vel_y, *vel_z, *ref_x, *ref_y, *ref_z;
  double dt;
  double lo[3], hi[3];  ///< domain box
  std::size_t begin, end;
};

/// One implementation of every pass, for one instruction set.
struct KernelTable {
  const char* name;
  void (*pair_filter)(FilterArgs&);
  void (*pair_law)(const LawArgs&);
  void (*wall_filter)(FilterArgs&);
  void (*wall_law)(const LawArgs&);
  bool (*kick)(const KickArgs&);  ///< true if a velocity became non-finite
  /// x += dt v; returns max |x - x_ref|^2 over the range, +inf if a centre left the domain.
  double (*drift)(const DriftArgs&);
};

/// Signed overlap of a sphere with a wall (> 0 touching) and the unit normal particle -> wall;
/// `margin` widens the wall's finite extent (used to find candidates). Reference arithmetic.
struct WallTouch {
  double overlap;
  double nx, ny, nz;
};
WallTouch wall_touch_reference(const WallGeometry& w, double x, double y, double z, double r, double margin);

}  // namespace dem::kernels
