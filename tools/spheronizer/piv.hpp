// The observation operator of the seed's PIV comparison (section 3.3, Figs 11-12): a camera looks
// through the wall at a sector of it. A particle is seen if its surface is close to the wall:
// above z_split (6 mm) only the first layer (gap below first_layer_gap), below it also particles
// farther in (gap below the curve's delta_r). The observed speed leaves out the radial component:
// |v| = sqrt(v_theta^2 + v_z^2). One distribution per delta_r, with a smooth density and its modes.
// Two ways of measuring the velocity: each seen particle's own (particle tracking with perfect
// identification), or PIV-like: displacement between two frames, averaged in interrogation
// windows of the unrolled wall (arc length x height).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <dem/dem.hpp>

namespace spheronizer {

struct CameraView {
  double wall_radius = 0.150;                  ///< [m]
  double theta_min = -0.25, theta_max = 0.25;  ///< the wall sector seen [rad], within [-pi, pi]
  /// a quarter wedge's pellets: each stands for its four quarter-turn copies, the one in the
  /// sector is seen (the sector narrower than 90 degrees: at most one copy)
  bool quarter_copies = false;
  double z_min = 0.0, z_max = 0.060;                    ///< [m]
  double z_split = 0.006;                               ///< [m]
  double first_layer_gap = 0.002;                       ///< surface-to-wall gap of the first layer [m]
  std::vector<double> delta_r = {0.002, 0.004, 0.008};  ///< [m], one curve each
};

struct SpeedDistribution {
  double delta_r = 0;
  std::vector<double> speeds;         ///< observed speeds [m/s]
  std::vector<double> speed_heights;  ///< where each speed was measured: the particle's z, or the window's centre [m]
  std::vector<double> heights;        ///< the height z of each particle seen [m] (the torus at the wall)
  std::vector<double> radii;          ///< the radius of each particle seen, one per observation [m] (the size mix)
  std::vector<double> bin_centre;     ///< histogram [m/s]
  std::vector<double> density;        ///< histogram density [s/m], integrates to 1
  std::vector<double> smooth;         ///< Gaussian kernel density on bin_centre [s/m]
  std::vector<double> modes;          ///< local maxima of the smooth density [m/s]
};

/// Adds the particles the camera sees in this frame to one distribution per delta_r.
void observe(const CameraView& cam, const dem::ParticleView& p, std::vector<SpeedDistribution>& out);

/// PIV-like camera: between consecutive frames, the displacement (arc length r*dtheta, height dz)
/// of each particle seen in both, divided by the frame interval; the velocities averaged per
/// interrogation window (edge `window`, at the displacement's midpoint); one speed per occupied
/// window and frame pair.
class PivLikeCamera {
 public:
  PivLikeCamera(CameraView cam, double window);
  void frame(double time, const dem::ParticleView& p, std::vector<SpeedDistribution>& out);

 private:
  struct Seen {
    std::uint32_t id;
    double r, theta, z;
  };
  CameraView cam_;
  double window_;
  double last_time_ = 0;
  bool have_last_ = false;
  std::vector<std::vector<Seen>> last_;  ///< per delta_r, sorted by id
};

/// The camera's apparent size mix beside the bed's: number fractions of the radii seen and of the
/// bed's radii in `bins` equal classes over the bed's range [lo, hi] (one class if all are equal).
struct SizeMix {
  std::vector<double> lo, hi;             ///< class bounds [m]
  std::vector<double> bed;                ///< number fraction of the bed's pellets
  std::vector<std::vector<double>> seen;  ///< per curve, number fraction of the observations
  double bed_mean = 0;
  std::vector<double> seen_mean;  ///< per curve [m]
};
SizeMix size_mix(const std::vector<double>& bed_radii, const std::vector<SpeedDistribution>& curves, int bins = 10);

/// Fills histogram, smooth density (bandwidth [m/s]; <= 0: Silverman's rule) and modes (peaks
/// above min_peak of the highest one).
void finish(SpeedDistribution& d, double bin_width, double bandwidth, double min_peak = 0.1);

/// Where a distribution's modes come from: the speeds in each mode's basin (between the smooth
/// density's lowest points below and above the mode; the first and last basins open-ended), their
/// share of all the curve's speeds, the mean height they were measured at, and their split over
/// the height bands edges[k] <= z < edges[k + 1] (shares of the basin's speeds).
struct ModeOrigin {
  double mode = 0, basin_lo = 0, basin_hi = 0;  ///< [m/s] (basin bounds +-inf at the ends)
  std::uint64_t speeds = 0;
  double share = 0, mean_height = 0;  ///< [-], [m]
  std::vector<double> band_share;
};
/// Needs d.modes and d.smooth (finish()); one entry per mode.
std::vector<ModeOrigin> mode_origins(const SpeedDistribution& d, const std::vector<double>& edges);

/// Local maxima of y(x) above min_peak of the highest (plateaus count once, at their first point).
std::vector<double> modes_of(const std::vector<double>& x, const std::vector<double>& y, double min_peak = 0.1);

/// A measured velocity distribution: CSV with a header line, columns velocity [m/s], density.
struct MeasuredDistribution {
  std::string source;
  std::vector<double> speed, density;  ///< density normalised to integrate to 1 (trapezoid)
  std::vector<double> modes;
};
/// Reads it; errors name the file and line (not two numbers, negative or non-increasing velocity,
/// negative density, fewer than 3 points, zero area).
dem::Result<MeasuredDistribution> read_measured(const std::string& path);

struct DistributionDistance {
  double total_variation = 0;  ///< 0.5 * integral |p - q| dv, in [0, 1]
  double wasserstein = 0;      ///< integral |P - Q| dv [m/s] (earth mover's distance)
};
/// Between our smooth density and the measured one (linear in between, zero outside its range).
DistributionDistance compare(const SpeedDistribution& ours, const MeasuredDistribution& measured);

}  // namespace spheronizer
