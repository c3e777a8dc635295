// `spheronizer calibrate compression FILE... [--out DIR]`: compression records to contact
// parameters (Table 1 layout, per-pellet fits, a partial config for `spheronizer run --config`),
// each record's fit checked by simulating the test, and the impact restitution with damping.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <dem/status.hpp>

namespace calibration {

struct CalibrateOptions {
  std::vector<std::string> files;
  std::string out_dir = "out/calibration";
  double density = 1500.0;  ///< pellet density for the simulations [kg/m^3]
  double damping = 0.0;     ///< zeta of the viscous term for the impact check
  double cor = 0.0;         ///< eq. 4's e of the contact (K2 = K1/e^2); 0: the calibrated e = sqrt(K1/K2)
  std::string match;        ///< "" | "K2" | "damping": adjust so that the effective e meets the calibrated e
  bool simulate = true;     ///< simulate each record's test
  double sim_speed = 0.0;   ///< platen speed of the simulated test [m/s]; 0: the record's test speed
  bool figures = true;
};

dem::Status calibrate_compression(const CalibrateOptions& o, const std::function<void(const std::string&)>& progress);

/// Parses the arguments after `calibrate compression`.
dem::Result<CalibrateOptions> parse_calibrate_arguments(const std::vector<std::string>& args);

/// The Walton-Braun response of two contacts in series with the measured K1, K2 (a single
/// contact with those stiffnesses) along a platen path [m] from the toe: the fitted curve.
std::vector<double> walton_braun_along(const std::vector<double>& travel, double k_load, double k_unload);

}  // namespace calibration
