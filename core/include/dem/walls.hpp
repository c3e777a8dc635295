// Analytic walls. Each knows its inside: the contact normal never flips, however deep the overlap.
// Kinematics: every wall translates at `velocity` (position at time t = reference + velocity t)
// and turns about its own axis at `angular_velocity` (which moves its surface, not its shape).
#pragma once
#include "dem/ids.hpp"

namespace dem {

/// Infinite plane through `point`, `normal` pointing into the domain (normalised on add).
struct PlaneWallDef {
  Vec3 point{0, 0, 0};     ///< [m]
  Vec3 normal{0, 0, 1};    ///< [-], non-zero
  Vec3 velocity{0, 0, 0};  ///< [m/s]
  MaterialId material{};
};

/// Inner side of a finite cylinder: axis through `base` along `axis`, radius `radius`, from the
/// base to base + height * axis. Particles are inside (distance from the axis < radius).
struct CylinderWallDef {
  Vec3 base{0, 0, 0};           ///< [m]
  Vec3 axis{0, 0, 1};           ///< [-], non-zero
  double radius = 0.15;         ///< [m], > 0
  double height = 0.24;         ///< [m], > 0
  double angular_velocity = 0;  ///< about `axis` [rad/s]
  MaterialId material{};
};

/// A flat disk (a lid, or a rotating plate): centre, normal pointing into the domain, radius.
/// It acts on particles whose centre projects inside the radius, from the normal's side only.
struct DiskWallDef {
  Vec3 center{0, 0, 0};         ///< [m]
  Vec3 normal{0, 0, 1};         ///< [-], non-zero
  double radius = 0.15;         ///< [m], > 0
  double angular_velocity = 0;  ///< about `normal` through `center` [rad/s]; a plate's speed
  Vec3 velocity{0, 0, 0};       ///< [m/s]
  MaterialId material{};
};

}  // namespace dem
