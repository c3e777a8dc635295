// `spheronizer piv`: the seed's PIV comparison (section 3.3): the case of Fig. 12 (750 rpm,
// 900 g), the wall camera during the averaging window, velocity distributions per delta_r with
// their modes, a measured distribution overlaid on request.
#pragma once
#include <functional>
#include <string>

#include <dem/status.hpp>

#include "config.hpp"

namespace spheronizer {

/// The settings of the PIV case over the REF case: ROT = 750 rpm, LOAD = 900 g, out/piv.
const char* piv_case_toml();

/// Runs the case with the camera of c.piv_*; writes piv_distribution.csv, piv_modes.csv,
/// piv_summary.json, piv_curve_<dr>mm.csv (the measured-file format) and fig_piv.png into
/// c.out_dir, beside the run's usual outputs. `measured` (may be empty): a CSV velocity [m/s],
/// density, overlaid and compared.
dem::Status run_piv(const Config& c, const std::string& measured,
                    const std::function<void(const std::string&)>& progress);

}  // namespace spheronizer
