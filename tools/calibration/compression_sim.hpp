// The compression test and the impact in simulation: one DEM sphere between two platens (plane
// walls) driven through the record's turning points at the test speed, and a two-body impact
// (pair or sphere on a wall) for the effective restitution with the viscous term on.
#pragma once
#include <vector>

#include <dem/dem.hpp>

namespace calibration {

struct SimulatedCompression {
  std::vector<double> displacement;  ///< platen travel from first touch [m]
  std::vector<double> force;         ///< on the moving platen [N]
  std::vector<int> segment;          ///< index of the turning point each sample moves towards
  double time_step = 0;              ///< [s]
  std::uint64_t steps = 0;
  double contact_period = 0;  ///< loading-branch period 2 pi sqrt(m / (2 K1_wall)) of the pellet [s]
};

/// Drives the upper platen from first touch through `turning` (platen travel targets [m],
/// alternately further in and back out) at `speed` [m/s]; records the force every `record_every`
/// of travel [m]. `wall_law` is the pellet-platen contact (its k_load per contact).
dem::Result<SimulatedCompression> simulate_compression(double diameter, double density, const dem::ContactLaw& wall_law,
                                                       const std::vector<double>& turning, double speed,
                                                       double record_every = 1e-6);

/// The effective restitution of a head-on impact at `speed` [m/s]: two equal spheres under the
/// pair law (wall = false) or one sphere on a plane under the wall law.
dem::Result<double> simulate_restitution(double diameter, double density, const dem::ContactLaw& law, bool wall,
                                         double speed = 0.5);

enum class RestitutionKnob { unloading_stiffness, damping };
/// Adjusts law.restitution (eq. 4's e, i.e. K2 = K1/e^2) or law.normal_damping_ratio so that the
/// simulated impact's effective restitution meets `target` within 1e-4; returns the adjusted law.
dem::Result<dem::ContactLaw> match_restitution(double target, double diameter, double density, dem::ContactLaw law,
                                               bool wall, RestitutionKnob knob);

}  // namespace calibration
