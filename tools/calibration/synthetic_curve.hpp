// Synthetic compression records from the Walton-Braun model (the generator of the calibration
// example and tests): a seating toe, loading on K1, an optional dwell with relaxation, unloading
// on K2, reloading, breakage, force and displacement noise, written as CSV or as a texture
// analyser text export. No measured curves ship with the seed; these stand in for them.
#pragma once
#include <cstdint>
#include <random>
#include <string>

#include "compression_curve.hpp"

namespace calibration {

/// The seating toe before the linear loading: a parabola F = K1 x^2 / (4 toe) meeting the line at
/// x = 2 toe, or Hertz-like F = K1 x^1.5 / (1.5 sqrt(3 toe)) meeting it at x = 3 toe (x: travel
/// after first touch). Either way the linear loading meets F = 0 at x = toe.
enum class ToeShape { parabolic, hertz };

/// How the settings lines state their unit: `Sample Diameter: 1.800 mm` (after the value) or
/// `Pellet diameter (mm): 1.800` (in brackets after the name).
enum class HeaderStyle { unit_after_value, unit_after_name };

struct SyntheticPellet {
  double k_load = 870.0;          ///< K1 [N/m]
  double k_unload = 9053.0;       ///< K2 [N/m] (K1 / 0.31^2)
  double diameter = 0.0018;       ///< [m]
  double cycle_force = 0.14;      ///< the first cycles unload at this force [N]
  int cycles = 1;                 ///< load-unload cycles before the last loading
  double breakage_force = 0.28;   ///< the last loading breaks the pellet here [N]; 0: no last loading
  double toe = 15e-6;             ///< seating: the linear loading meets F = 0 this far after first touch [m]
  double gap = 20e-6;             ///< platen travel before first touch [m]
  double speed = 1e-4;            ///< platen speed [m/s]
  double sample_rate = 500.0;     ///< [1/s]
  double dwell_s = 0.0;           ///< hold at each cycle's peak [s]
  double dwell_relaxation = 0.0;  ///< fraction of the force lost during the dwell
  double unload_stop = 0.0;       ///< the record's unloading stops at this fraction of the peak force (0: past zero)
  double force_noise = 0.5e-3;    ///< standard deviation [N] ...
  double force_noise_rel = 0.0;   ///< ... plus this fraction of the force
  double displacement_noise = 0.05e-6;  ///< standard deviation [m]
  ToeShape toe_shape = ToeShape::parabolic;
  std::uint64_t seed = 1;
};

/// The test and the recorder of a synthetic data set. The default is the example set's: force
/// noise 0.5 mN, a parabolic 15-25 um toe, every pellet broken at the end. analyser_like() is
/// closer to a real analyser: force noise 2 mN + 0.4 % of the force (four times the example's),
/// a Hertz-like toe, and a third of the pellets unloaded without breaking.
struct RecordStyle {
  double force_noise = 0.5e-3, force_noise_rel = 0.0;  ///< [N], fraction of the force
  ToeShape toe_shape = ToeShape::parabolic;
  bool some_unbroken = false;  ///< a third of the pellets (a pattern across the variants) do not break
  static RecordStyle analyser_like() { return {2e-3, 0.004, ToeShape::hertz, true}; }
};

/// Pellet k of a synthetic data set drawn from the seed's Table 1 (see make_compression_curves):
/// K1, e, F_b and the strength log-normal with Table 1's mean and std, d from the strength.
/// `strength` receives the drawn compression strength [Pa]. The random draws do not depend on
/// `style` (the same seed gives the same pellets in either style); an unbroken pellet keeps its
/// drawn F_b and strength in `strength` but has breakage_force = 0.
SyntheticPellet draw_table1_pellet(std::mt19937_64& rng, int k, double& strength, const RecordStyle& style = {});
/// The pellets that do not break under some_unbroken: one in three, across the cycle and dwell variants.
bool is_unbroken_pellet(int k);

/// The record (lines numbered as in the CSV that write_csv writes).
CompressionCurve make_curve(const SyntheticPellet& p);
/// CSV: "# diameter_mm: ... mm" and "# test speed: ... mm/s" (or "# Pellet diameter (mm): ..."
/// and "# Test speed (mm/s): ..."), then displacement_mm,force_N,time_s.
bool write_csv(const CompressionCurve& c, const std::string& path, HeaderStyle h = HeaderStyle::unit_after_value);
/// A texture-analyser style text export: settings lines, a tab-separated column header with
/// units, force in grams-force, distance in mm, time in sec.
bool write_ta_export(const CompressionCurve& c, const std::string& path, HeaderStyle h = HeaderStyle::unit_after_value);

}  // namespace calibration
