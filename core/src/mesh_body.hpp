// A triangle mesh as a wall (a plate from CAD, a container), static or turning about an axis.
// Features: the mesh is split into patches = connected sets of triangles joined across flat or
// convex edges (the 10 triangles of a stud, the floor disk); one patch is one contact whose
// history carries across its triangles, so a sphere rolling over shared edges never restarts its
// spring, and a shared edge or vertex is never counted twice. The contact point is the closest
// point of the patch. A contact freezes its side at first touch: if the centre later lies behind
// the closest face (deep overlap), the patch acts as the plane through its support point along
// the frozen normal, so the normal never flips to a far face. The mesh is binned once in its own
// frame; particles are rotated into that frame (no moving geometry).
// MeshContact::liggghts replaces the patches by LIGGGHTS 3.8's per-triangle contacts (walls.hpp);
// the patches stay for the set-up check (behind) and the stud heights of the overlap classes.
#pragma once
#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <vector>

#include "dem/walls.hpp"
#include "feature_wall.hpp"
#include "stl_reader.hpp"

namespace dem::detail {

class MeshBody final : public FeatureWall {
 public:
  /// `origin`, `axis`: the rotation axis (axis normalised by the caller); omega about it [rad/s].
  MeshBody(TriangleMesh mesh, const double origin[3], const double axis[3], double angular_velocity,
           MeshContact contact = MeshContact::patches);

  int touches(const WallFrame& f, const double x[3], double r, const FrozenSide& frozen, FeatureTouch* out,
              int capacity, double gap = 0.0) const override;
  [[nodiscard]] bool near(const double x[3], double r, double margin) const override;
  bool behind(const WallFrame& f, const double x[3], double r, std::uint32_t& feature, double& depth) const override;
  [[nodiscard]] const char* kind_name() const override { return "mesh"; }
  [[nodiscard]] double feature_height(std::uint32_t feature) const override;
  [[nodiscard]] std::uint64_t dropped_touches() const override { return dropped_.load(std::memory_order_relaxed); }

  [[nodiscard]] std::uint32_t patch_count() const { return patches_; }
  [[nodiscard]] std::size_t triangle_count() const { return mesh_.triangles.size(); }
  /// LIGGGHTS mode's activation flags (bit k: edge k = node k to node k+1, corner k = node k).
  /// (0 in patch mode, where they are not set up)
  [[nodiscard]] std::uint8_t edge_active(std::uint32_t triangle) const {
    return triangle < edge_active_.size() ? edge_active_[triangle] : 0;
  }
  [[nodiscard]] std::uint8_t corner_active(std::uint32_t triangle) const {
    return triangle < corner_active_.size() ? corner_active_[triangle] : 0;
  }

  /// LIGGGHTS 3.8's default curvature: two faces are coplanar when |n . n'| reaches cos(0.256 deg).
  static constexpr double kLiggghtsCurvature = 1.0 - 1e-5;
  /// LIGGGHTS' node precision [m] (fix mesh/surface default), which sets the barycentric tolerance.
  static constexpr double kLiggghtsPrecision = 1e-8;

 private:
  /// Every triangle binned in a cell within `reach` of p (mesh frame), once per cell it is in.
  template <class Visit>
  void for_each_binned(const double p[3], double reach, Visit&& visit) const;
  void set_up_liggghts(const std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>>& edges);
  int touches_triangles(const WallFrame& f, const double x[3], const double p[3], double r, const FrozenSide& frozen,
                        FeatureTouch* out, int capacity, double gap) const;
  /// LIGGGHTS' closest point of triangle i to p (mesh frame): false if it lies on an inactive edge or corner.
  bool liggghts_closest(std::uint32_t i, const double p[3], double q[3], bool& face) const;

  // LIGGGHTS mode, per triangle: unit edge vectors (node k to node k+1), lengths, flags, the node
  // whose obtuse angle LIGGGHTS honours (only node 2, -1 if none), the barycentric tolerance, and
  // the coplanar neighbours (sharing an edge or a node, |n . n'| > curvature) as CSR, ascending
  std::vector<std::array<double, 9>> edge_vec_;
  std::vector<std::array<double, 3>> edge_len_;
  std::vector<std::uint8_t> edge_active_, corner_active_;
  std::vector<std::int8_t> obtuse_node_;
  std::vector<double> bary_tol_;
  std::vector<std::uint32_t> coplanar_start_, coplanar_;
  TriangleMesh mesh_;
  MeshContact contact_;
  mutable std::atomic<std::uint64_t> dropped_{0};  ///< touching triangles beyond a call's capacity
  std::vector<std::array<double, 3>> normal_;      ///< per triangle, from the vertex order (right hand)
  std::vector<std::array<double, 4>> bound_;       ///< per triangle: bounding sphere centre and radius
  std::vector<std::uint32_t> patch_;               ///< per triangle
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
