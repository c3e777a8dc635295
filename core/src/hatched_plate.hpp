// The analytic cross-hatched friction plate: a disk whose top is a square grid of grooves leaving
// square studs. Contacts are found in the plate's own frame (the particle is rotated by -theta,
// the plate never moves); every touching stud, and the groove floor, is its own contact.
//   plate frame: origin at the floor centre, axes e1, e2 (grid directions at theta = 0), n up;
//   floor = the plane w = 0 inside the radius; stud (i, j) = [ip - a/2, ip + a/2] x
//   [jp - a/2, jp + a/2] x [0, h], pitch p = a + groove; a stud exists if its four corners lie
//   within the radius ("only whole studs"). Feature 0 is the floor, stud (i, j) is
//   1 + (i + N)(2N + 1) + (j + N).
// A contact freezes its side at first touch (the outward normal m0 in the plate frame): if the
// centre later lies inside a stud, the stud acts as the plane through its support point along
// m0, so the normal never flips to a far face; a centre past the stud's mid-plane along m0, or
// below the floor, marks the contact tunnelled.
#pragma once
#include <cstdint>

#include "dem/walls.hpp"
#include "feature_wall.hpp"

namespace dem::detail {

struct HatchedPlate final : FeatureWall {
  double center[3], e1[3], e2[3], n[3];
  double radius, stud, groove, depth, pitch;
  int lattice;       ///< N: studs have |i|, |j| <= N
  bool whole_studs;  ///< rim treatment: corners (true) or centres inside

  static HatchedPlate from(const HatchedPlateDef& d);
  [[nodiscard]] bool stud_exists(int i, int j) const;
  [[nodiscard]] std::uint32_t feature_of(int i, int j) const {
    return 1u + static_cast<std::uint32_t>((i + lattice) * (2 * lattice + 1) + (j + lattice));
  }
  [[nodiscard]] std::uint32_t stud_count() const;

  int touches(const WallFrame& f, const double x[3], double r, const FrozenSide& frozen, FeatureTouch* out,
              int capacity, double gap = 0.0) const override;
  [[nodiscard]] bool near(const double x[3], double r, double margin) const override;
  bool behind(const WallFrame& f, const double x[3], double r, std::uint32_t& feature, double& depth) const override;
  [[nodiscard]] const char* kind_name() const override { return "hatched plate"; }
  [[nodiscard]] double feature_height(std::uint32_t feature) const override;
  [[nodiscard]] std::int64_t feature_turned(std::uint32_t feature, int quarter_turns) const override;
};

}  // namespace dem::detail
