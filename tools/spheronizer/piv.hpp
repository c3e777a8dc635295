// The observation operator of the seed's PIV comparison (section 3.3, Figs 11-12): a camera looks
// through the wall at a sector of it. A particle is seen if its surface is close to the wall:
// above z_split (6 mm) only the first layer (gap below first_layer_gap), below it also particles
// farther in (gap below the curve's delta_r). The observed speed leaves out the radial component:
// |v| = sqrt(v_theta^2 + v_z^2). One distribution per delta_r, with a smooth density and its modes.
#pragma once
#include <vector>

#include <dem/dem.hpp>

namespace spheronizer {

struct CameraView {
  double wall_radius = 0.150;                           ///< [m]
  double theta_min = -0.25, theta_max = 0.25;           ///< the wall sector seen [rad]
  double z_min = 0.0, z_max = 0.060;                    ///< [m]
  double z_split = 0.006;                               ///< [m]
  double first_layer_gap = 0.002;                       ///< surface-to-wall gap of the first layer [m]
  std::vector<double> delta_r = {0.002, 0.004, 0.008};  ///< [m], one curve each
};

struct SpeedDistribution {
  double delta_r = 0;
  std::vector<double> speeds;      ///< observed speeds [m/s]
  std::vector<double> bin_centre;  ///< histogram [m/s]
  std::vector<double> density;     ///< histogram density [s/m], integrates to 1
  std::vector<double> smooth;      ///< Gaussian kernel density on bin_centre [s/m]
  std::vector<double> modes;       ///< local maxima of the smooth density [m/s]
};

/// Adds the particles the camera sees in this frame to one distribution per delta_r.
void observe(const CameraView& cam, const dem::ParticleView& p, std::vector<SpeedDistribution>& out);
/// Fills histogram, smooth density (bandwidth [m/s]; <= 0: Silverman's rule) and modes (peaks
/// above min_peak of the highest one).
void finish(SpeedDistribution& d, double bin_width, double bandwidth, double min_peak = 0.1);

}  // namespace spheronizer
