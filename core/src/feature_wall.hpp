// Walls made of many features (the analytic hatched plate, triangle meshes): each feature a
// particle touches is its own contact with its own history. A feature wall is seen from its own
// frame: the particle is rotated by -theta about the wall's axis, the wall never moves.
#pragma once
#include <cmath>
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
  /// A new contact's history comes from this feature's live contact with the same particle (a mesh
  /// in LIGGGHTS mode: a face contact takes over a coplanar neighbour's), kNoFeature: fresh.
  std::uint32_t inherit;
};
inline constexpr std::uint32_t kNoFeature = 0xffffffffu;

/// How the touch finder learns an existing contact's frozen side: false if the feature has no
/// live contact with this particle.
struct FrozenSide {
  virtual bool of(std::uint32_t feature, double out[3]) const = 0;
  virtual ~FrozenSide() = default;
};

class FeatureWall {
 public:
  virtual ~FeatureWall() = default;
  /// The wall's angle: theta = phase + omega t.
  [[nodiscard]] WallFrame frame(double time) const {
    const double theta = phase_ + omega_ * time;
    return {std::cos(theta), std::sin(theta)};
  }
  [[nodiscard]] double angular_velocity() const { return omega_; }
  /// Changes the angular velocity at `time`, keeping the angle continuous there.
  void set_angular_velocity(double omega, double time) {
    phase_ += (omega_ - omega) * time;
    omega_ = omega;
  }
  /// The angle's state, for saving and restoring a run.
  void angle_state(double& phase, double& omega) const {
    phase = phase_;
    omega = omega_;
  }
  void set_angle_state(double phase, double omega) {
    phase_ = phase;
    omega_ = omega;
  }
  /// All features touching the sphere (lab centre x, radius r), and with `gap` > 0 also those
  /// within that gap of its surface (overlap > -gap: a liquid bridge's reach); at most `capacity`.
  virtual int touches(const WallFrame& f, const double x[3], double r, const FrozenSide& frozen, FeatureTouch* out,
                      int capacity, double gap = 0.0) const = 0;
  /// True if the sphere may come within `margin` of the wall at any angle (candidate search).
  [[nodiscard]] virtual bool near(const double x[3], double r, double margin) const = 0;
  /// True if the sphere's centre lies inside the wall's solid, or behind its surface within r of
  /// it (below a plate's floor, inside a stud, behind every nearby face of a mesh patch): a state
  /// no contact can start from with the right side. Sets the feature and how far behind [m].
  /// For the check of new spheres (once, before their first step), not the step.
  virtual bool behind(const WallFrame& f, const double x[3], double r, std::uint32_t& feature, double& depth) const = 0;
  /// Touching features a touches() call found beyond its capacity and left out, so far (a count
  /// the world reports as a warning; 0 for walls that cannot exceed it).
  [[nodiscard]] virtual std::uint64_t dropped_touches() const { return 0; }
  /// "hatched plate", "mesh": for messages.
  [[nodiscard]] virtual const char* kind_name() const = 0;
  /// The feature's extent along its normal that counts as "deep" (the stud height): overlap
  /// classes report contacts deeper than this; infinity where it has no meaning.
  [[nodiscard]] virtual double feature_height(std::uint32_t feature) const = 0;
  /// The feature a contact is with once its sphere is turned by `quarter_turns` x 90 degrees
  /// about the z axis (the quarter wedge), or -1 if the wall does not have that symmetry.
  [[nodiscard]] virtual std::int64_t feature_turned(std::uint32_t feature, int quarter_turns) const {
    (void)feature;
    (void)quarter_turns;
    return -1;
  }

 protected:
  FeatureWall() = default;
  FeatureWall(double phase, double omega) : phase_(phase), omega_(omega) {}
  double phase_ = 0.0;  ///< [rad]
  double omega_ = 0.0;  ///< about the wall's axis [rad/s]
};

}  // namespace dem::detail
