// Plain data handed from the core to the contact passes: raw columns, law table, walls.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "contact_slots.hpp"

namespace dem::kernels {

/// One material pair's contact law, precomputed on the scalar side (sqrt and 1/e^2 done once).
struct LawRecord {
  double k_load, k_unload, plastic_fraction;
  double damping_load, damping_unload;
  double k_tangential, inv_k_tangential, damping_tangential;
  double friction;
};

struct ParticleColumns {
  const double *pos_x, *pos_y, *pos_z, *vel_x, *vel_y, *vel_z, *omega_x, *omega_y, *omega_z;
  const double *radius, *mass;
  const std::uint32_t* id;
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

/// Slots [begin, end) of one block. Slots whose contact begins or ends are appended to the
/// block's own lists (the core concatenates them in block order).
struct PassArgs {
  ParticleColumns particles;
  detail::ContactSlots* slots;
  const LawRecord* laws;
  const WallGeometry* walls;  ///< wall passes only
  double dt;
  std::uint64_t step;
  std::size_t begin, end;
  std::vector<std::uint32_t>* began;
  std::vector<std::uint32_t>* ended;
};

// The reference (oracle) passes: one contact at a time, in slot order.
void pair_pass_reference(const PassArgs& args);
void wall_pass_reference(const PassArgs& args);

/// Signed overlap of a sphere with a wall (> 0 touching) and the unit normal particle -> wall.
/// Used by the passes and by the neighbour rebuild, so both see the same bits.
struct WallTouch {
  double overlap;
  double nx, ny, nz;
};
WallTouch wall_touch_reference(const WallGeometry& w, double x, double y, double z, double r);

}  // namespace dem::kernels
