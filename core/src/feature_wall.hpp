// Walls made of many features (the analytic hatched plate, triangle meshes): each feature a
// particle touches is its own contact with its own history. A feature wall is seen from its own
// frame: the particle is rotated by -theta about the wall's axis, the wall never moves.
#pragma once
#include <cstdint>

namespace dem::detail {

/// The wall's rotation at one time: theta = orientation + omega t.
struct WallFrame {
  double cos_theta, sin_theta;
};

struct FeatureTouch {
  std::uint32_t feature;
  double overlap;      ///< > 0 [m]
  double normal[3];    ///< particle -> wall, lab frame
  double velocity[3];  ///< wall surface velocity at the contact point, lab frame [m/s]
  double frozen[3];    ///< outward normal of the side, wall frame (kept from first touch)
  bool tunnelled;      ///< the centre is past the feature's mid-plane along its side
};

/// How the touch finder learns an existing contact's frozen side: false if the feature has no
/// live contact with this particle.
struct FrozenSide {
  virtual bool of(std::uint32_t feature, double out[3]) const = 0;
  virtual ~FrozenSide() = default;
};

class FeatureWall {
 public:
  virtual ~FeatureWall() = default;
  [[nodiscard]] virtual WallFrame frame(double time) const = 0;
  /// Changes the angular velocity at `time`, keeping the angle continuous there.
  virtual void set_angular_velocity(double omega, double time) = 0;
  /// The angle's state (theta = phase + omega t), for saving and restoring a run.
  virtual void angle_state(double& phase, double& omega) const = 0;
  virtual void set_angle_state(double phase, double omega) = 0;
  /// All features touching the sphere (lab centre x, radius r); at most `capacity`.
  virtual int touches(const WallFrame& f, const double x[3], double r, const FrozenSide& frozen, FeatureTouch* out,
                      int capacity) const = 0;
  /// True if the sphere may come within `margin` of the wall at any angle (candidate search).
  [[nodiscard]] virtual bool near(const double x[3], double r, double margin) const = 0;
  /// The feature's extent along its normal that counts as "deep" (the stud height): overlap
  /// classes report contacts deeper than this; infinity where it has no meaning.
  [[nodiscard]] virtual double feature_height(std::uint32_t feature) const = 0;
};

}  // namespace dem::detail
