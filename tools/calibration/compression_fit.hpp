// The analysis of one pellet's compression record: cycles, toe, loading stiffness K1, unloading
// stiffness K2, residual deformation delta_0, breakage, compression strength and the two
// restitution estimates (eq. 4's sqrt(K1/K2) and the energy ratio). SI inside.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <dem/status.hpp>

#include "compression_curve.hpp"

namespace calibration {

// The thresholds below marked "dev set" were fixed on the development seeds of the noise test
// (tests/calibration/calibration_test.cpp, CompressionFitAnalyserNoise) and checked on others.
struct FitSettings {
  double loading_lo = 0.2, loading_hi = 0.8;  ///< linear loading range, fractions of the peak force
  double loading_core = 0.5;                  ///< the range first fitted is [loading_core, loading_hi]
  double toe_sigmas = 3.5;                    ///< a block of the range's lower part leaving the line by more
                                              ///< than this many of its standard errors is the toe (dev set)
  std::size_t toe_block = 16;                 ///< samples per block of that test
  bool toe_model = true;                      ///< K1 from the toe-and-line fit (else the line walk alone)
  double toe_fit_hi = 0.95;       ///< the toe-and-line fit: the first loading up to this of its peak (dev set)
  double k1_max_line_se = 0.015;  ///< K1's standard error from the linear part alone beyond this
                                  ///< fraction: "toe only", left out of Table 1 (dev set)
  double unloading_lo = 0.3, unloading_hi = 0.9;  ///< unloading fit range, fractions of the turning point's force
  bool unloading_with_reloading = true;           ///< K2 also from the next loading's climb back to the turning point
  double breakage_drop = 0.2;         ///< breakage: while loading, the force falls by this fraction of the running peak
  double breakage_sigmas = 5.0;       ///< ... and by at least this many noise sigmas at the peak force (dev set)
  std::size_t smoothing = 8;          ///< samples of the trailing mean the peak and the fall are read on
  std::size_t breakage_confirm = 16;  ///< ... and the fall lasts this many samples with the platen advancing
  double reversal = 0.02;             ///< a displacement reversal by this fraction of the range starts an unloading
  double jitter = 0.002;              ///< backward steps below this fraction of the range are noise
};

/// The force noise of a record, sigma(F) = floor + rel * |F|, from the robust spread (MAD) of
/// the force's second differences (a straight segment has none) at low and at high force.
struct NoiseModel {
  double floor = 0;  ///< [N]
  double rel = 0;    ///< fraction of the force
  [[nodiscard]] double at(double force) const { return floor + rel * (force < 0 ? -force : force); }
};
NoiseModel estimate_noise(const CompressionCurve& c);

struct Cycle {
  std::size_t load_begin = 0, load_end = 0;      ///< sample range of the loading (load_end: peak displacement reached)
  std::size_t unload_begin = 0, unload_end = 0;  ///< the unloading (unload_begin: end of a dwell); 0, 0 if none
};

struct PelletFit {
  std::string source;
  double diameter = 0;              ///< [m]; 0 if unknown
  std::vector<Cycle> cycles;        ///< the cycles found
  double toe = 0;                   ///< displacement where the linear loading meets F = 0 [m]
  double k_load = 0;                ///< K1 [N/m]
  double loading_r2 = 0;            ///< coefficient of determination of the linear loading fit
  double loading_from = 0;          ///< the line walk's lower force bound (above the toe's curvature) [N]
  double toe_contact = 0;           ///< the toe-and-line fit: first touch [m] (record's displacement) ...
  double toe_knee = 0;              ///< ... the knee, toe to line, from first touch [m] ...
  double toe_exponent = 0;          ///< ... and the toe's exponent (F ~ u^p; 0: no toe-and-line fit)
  double k1_line_se = 0;            ///< K1's relative standard error from the linear part alone
  std::size_t k1_line_samples = 0;  ///< samples on the linear part (past the knee, later virgin loadings)
  bool k1_toe_only = false;         ///< too little linear loading to pin K1 (k1_line_se > k1_max_line_se): flagged
  NoiseModel noise;                 ///< the record's force noise
  double peak_force = 0;            ///< [N] at the first unloading (or the breakage)
  double overlap_max = 0;           ///< delta_max: displacement at the first unloading, from the toe [m]
  bool has_unloading = false;
  double k_unload = 0;                    ///< K2 [N/m], the unloading line through the turning point
  double pivot_force = 0;                 ///< the turning point's force the unloading line passes [N]
  std::size_t unloading_samples = 0;      ///< samples of the K2 fit
  double residual = 0;                    ///< delta_0 where the unloading line meets F = 0, from the toe [m]
  double residual_model = 0;              ///< delta_max (1 - K1/K2) [m]
  double dwell_relaxation = 0;            ///< force lost at constant displacement before unloading [N]
  double unload_end_force = 0;            ///< force where the recorded unloading ends [N] (>0: not returned to zero)
  double restitution_stiffness = 0;       ///< sqrt(K1/K2), eq. 4
  double restitution_energy = 0;          ///< sqrt(W_unload / W_load)
  double work_load = 0, work_unload = 0;  ///< [J]
  bool broken = false;
  double breakage_force = 0;         ///< [N]
  double breakage_displacement = 0;  ///< from the toe [m]
  double strength = 0;               ///< compression strength 4 F_b / (pi d^2) [Pa]; 0 if unknown
  double test_speed = 0;             ///< platen speed [m/s] (stated, or the median loading speed)
};

/// Analyses one record. Errors name the file and line: a loading displacement that goes back and
/// forth (not monotonic), no unloading branch in an unbroken pellet, no linear loading range.
dem::Result<PelletFit> fit_pellet(const CompressionCurve& c, const FitSettings& s = {});

/// The Walton-Braun curve of a fit at platen displacement d (from the toe) on the loading
/// (first virgin loading) or unloading branch [N].
double fitted_force(const PelletFit& f, double d, bool unloading);

}  // namespace calibration
