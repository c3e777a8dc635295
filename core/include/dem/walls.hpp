// Analytic walls. Each knows its inside: the contact normal never flips, however deep the overlap.
// Kinematics: every wall translates at `velocity` (position at time t = reference + velocity t)
// and turns about its own axis at `angular_velocity` (which moves its surface, not its shape).
#pragma once
#include <cstddef>
#include <cstdint>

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

/// The cross-hatched friction plate of a spheronizer, analytic: a disk (radius, centre = the
/// groove floor's centre, normal pointing into the domain) whose top is a square grid of
/// grooves leaving square studs, turning about its normal. Defaults (the seed's Figure 1 gives no
/// dimensions): 3 mm studs, 2 mm grooves, 1.5 mm deep (pitch 5 mm), grid along x and y with a
/// stud on the axis, only whole studs inside the radius (as the LIGGGHTS peer deck's mesh); the
/// groove floor extends to the radius. Stud tops lie at centre + groove_depth * normal.
/// Which studs a plate keeps at its rim.
enum class RimTreatment : std::uint8_t {
  whole_studs,         ///< only studs whose four corners lie within the radius (the peer deck's mesh)
  stud_centres_inside  ///< every stud whose centre lies within the radius (studs may overhang it)
};

struct HatchedPlateDef {
  Vec3 center{0, 0, 0};          ///< [m]
  Vec3 normal{0, 0, 1};          ///< [-], non-zero
  double radius = 0.15;          ///< [m], > 0
  double stud_size = 0.003;      ///< square stud side [m], > 0
  double groove_width = 0.002;   ///< [m], > 0
  double groove_depth = 0.0015;  ///< stud height above the groove floor [m], > 0
  double orientation = 0.0;      ///< grid angle about the normal at t = 0 [rad]
  double angular_velocity = 0;   ///< about `normal` [rad/s]
  RimTreatment rim = RimTreatment::whole_studs;
  MaterialId material{};
};

/// How a mesh wall's triangles become contacts.
enum class MeshContact {
  /// One contact per touching patch (connected triangles across flat or convex edges: a stud, the
  /// floor), its history carried across the patch's triangles, its side frozen at first touch.
  patches,
  /// LIGGGHTS 3.8's rules (fix wall/gran on a fix mesh/surface, default curvature 0.256 deg): one
  /// contact per touching triangle, closest point by the projection's barycentric region; a shared
  /// edge between coplanar triangles is inactive, any other shared edge active on the triangle of
  /// the larger index only, a vertex active on the largest index of its fan (none inside a flat
  /// region or on a straight crease); a triangle whose closest feature is inactive gives no
  /// contact; a new face contact is dropped if a coplanar neighbour (sharing an edge or a vertex)
  /// already touches in this step, and takes over the history of a coplanar neighbour's live
  /// contact; contacts are two-sided (normal from the closest point to the centre), the wall's
  /// velocity taken at the closest point. Triangle index = the order in the file of the kept
  /// triangles.
  liggghts,
};

/// A triangle mesh as a wall: from an STL file (ASCII or binary) or from arrays, static or
/// turning about an axis. Triangles' vertex order gives their outward normal (right hand), the
/// side particles are on. See ARCHITECTURE.md for how patches become contacts. An STL file is
/// binary when its size is 84 + 50 n for its count n (whatever its header says), else ASCII;
/// its zero-area triangles are dropped with a warning (log and World::warnings()), and a file
/// with none left, or with a coordinate that is not finite or beyond 1e6 m after stl_scale, is
/// refused naming the triangle.
struct MeshWallDef {
  const char* stl_path = nullptr;  ///< read this file if set; else vertices/triangles below
  double stl_scale = 1.0;          ///< file units to metres (1e-3 for a file in mm); > 0
  const Vec3* vertices = nullptr;  ///< [m]
  std::size_t vertex_count = 0;
  const std::uint32_t* triangles = nullptr;  ///< 3 vertex indices per triangle
  std::size_t triangle_count = 0;
  Vec3 offset{0, 0, 0};         ///< added to every vertex (after stl_scale) [m]
  Vec3 origin{0, 0, 0};         ///< a point on the rotation axis [m]
  Vec3 axis{0, 0, 1};           ///< [-], non-zero
  double angular_velocity = 0;  ///< about `axis` [rad/s]
  MaterialId material{};
  MeshContact contact = MeshContact::patches;
};

}  // namespace dem
