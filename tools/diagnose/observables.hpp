// What the diagnosis compares (issue 18, part 2): observables computed by one code from a recording
// or from the model's camera, so that both sides are the same numbers. Per height band: the things
// seen per frame, the mean and spread of each velocity component; over the whole view: the height
// quantiles of what is seen, the speed quantiles and modes (the seed's Fig. 12), and the time
// correlation of the frame-mean velocity and of the count seen. Uncertainty of a recording's
// observables: a moving-block bootstrap over frames (the block as long as the flow's memory).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "recording.hpp"

namespace diagnose {

/// Height bands [m] in the recording's z: edges[k] <= z < edges[k + 1].
struct Bands {
  std::vector<double> edges;
  std::string label(std::size_t k) const;  ///< "z 0-5 mm"
};
/// The field of view's height (or 0 to 60 mm without [piv]) cut into bands of `width` [m].
Bands default_bands(const CameraSpec& c, double width = 0.005);

struct Observable {
  std::string name;  ///< e.g. "mean_u_theta"
  std::string band;  ///< "z 0-5 mm", or "all"
  std::string unit;  ///< "m/s", "1/frame", "mm", "-"
  double value = 0;  ///< NaN where it cannot be formed (an empty band)
};

struct ObservableSet {
  std::vector<Observable> items;
  /// The speed distribution over the whole view (not scored; its modes are): histogram density on
  /// bins of `speed_bin` [m/s] from 0, and its modes (local maxima of a Gaussian kernel density).
  std::vector<double> speed_density;
  double speed_bin = 0.05;
  std::vector<double> speed_modes;
};

/// Options of the computation.
struct ObservableOptions {
  Bands bands;
  std::vector<double> correlation_lags_s = {0.01, 0.05};  ///< lags of the time correlations [s]
  double speed_bin = 0.05;                                ///< [m/s]
  std::uint32_t min_samples = 20;  ///< a band's velocity statistics need this many samples (else NaN)
};

/// The observables of `frames` (in time order, a constant interval `frame_interval` [s] apart).
ObservableSet compute_observables(const std::vector<Frame>& frames, double frame_interval, const ObservableOptions& o);

/// The integrated autocorrelation time of the frame-mean u_theta, in frames (>= 1): the block of
/// the bootstrap is twice it.
double integrated_correlation_frames(const std::vector<Frame>& frames);

/// Moving-block bootstrap over frames: `resamples` series of the same length made of blocks of
/// `block` consecutive frames drawn with replacement (seeded), each one's observables; returns the
/// standard deviation of each item across the resamples (NaN where an item was NaN in any).
std::vector<double> bootstrap_sd(const std::vector<Frame>& frames, double frame_interval, const ObservableOptions& o,
                                 std::uint32_t block, std::uint32_t resamples, std::uint64_t seed);

}  // namespace diagnose
