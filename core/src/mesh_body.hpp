// A triangle mesh as a wall (a plate from CAD, a container), static or turning about an axis.
// Features: the mesh is split into patches = connected sets of triangles joined across flat or
// convex edges (the 10 triangles of a stud, the floor disk); one patch is one contact whose
// history carries across its triangles, so a sphere rolling over shared edges never restarts its
// spring, and a shared edge or vertex is never counted twice. The contact point is the closest
// point of the patch. A contact freezes its side at first touch: if the centre later lies behind
// the closest face (deep overlap), the patch acts as the plane through its support point along
// the frozen normal, so the normal never flips to a far face. The mesh is binned once in its own
// frame; particles are rotated into that frame (no moving geometry).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "feature_wall.hpp"
#include "stl_reader.hpp"

namespace dem::detail {

class MeshBody final : public FeatureWall {
 public:
  /// `origin`, `axis`: the rotation axis (axis normalised by the caller); omega about it [rad/s].
  MeshBody(TriangleMesh mesh, const double origin[3], const double axis[3], double angular_velocity);

  int touches(const WallFrame& f, const double x[3], double r, const FrozenSide& frozen, FeatureTouch* out,
              int capacity, double gap = 0.0) const override;
  [[nodiscard]] bool near(const double x[3], double r, double margin) const override;
  bool behind(const WallFrame& f, const double x[3], double r, std::uint32_t& feature, double& depth) const override;
  [[nodiscard]] const char* kind_name() const override { return "mesh"; }
  [[nodiscard]] double feature_height(std::uint32_t feature) const override;

  [[nodiscard]] std::uint32_t patch_count() const { return patches_; }
  [[nodiscard]] std::size_t triangle_count() const { return mesh_.triangles.size(); }

 private:
  TriangleMesh mesh_;
  std::vector<std::array<double, 3>> normal_;  ///< per triangle, from the vertex order (right hand)
  std::vector<std::array<double, 4>> bound_;   ///< per triangle: bounding sphere centre and radius
  std::vector<std::uint32_t> patch_;           ///< per triangle
  std::uint32_t patches_ = 0;
  std::vector<std::vector<std::uint32_t>> patch_vertices_;
  std::vector<std::array<double, 3>> patch_centroid_;
  std::vector<double> patch_height_;  ///< extent along the patch's mean normal (0 for a flat patch)
  double origin_[3], axis_[3];
  // bins of triangles over the mesh's bounding box (its own frame)
  double lo_[3], cell_;
  int dims_[3];
  std::vector<std::uint32_t> bin_start_, bin_tri_;
  // bounds about the axis, for the candidate search
  double radial_max_, axial_min_, axial_max_;
};

}  // namespace dem::detail
