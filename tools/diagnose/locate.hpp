// Where a recording and the model differ (issue 18, part 2): each observable of the recording
// against the mean of the model's replicas (packings), in units of their combined uncertainty:
//   sigma^2 = bootstrap variance of the recording (its frames)
//           + the packings' excess variance (replica spread beyond the replicas' own bootstrap:
//             the recording is one packing too)
//           + the model mean's variance (replica spread / number of replicas).
// An observable differs where |z| exceeds the threshold (set on the development recordings, see
// the diagnosis README); a recording with no differing observable is clean.
#pragma once
#include <string>
#include <vector>

#include <dem/status.hpp>

#include "observables.hpp"

namespace diagnose {

struct Comparison {
  std::string name, band, unit;
  double recording = 0, recording_sd = 0;
  double model = 0, model_sd = 0;  ///< mean of the replicas, and the spread of one replica about it
  double sigma = 0;                ///< the combined uncertainty of recording - model
  double z = 0;                    ///< (recording - model) / sigma; NaN where either side is NaN
  bool differs = false;
};

struct Located {
  std::vector<Comparison> rows;
  double z_threshold = 0;
  bool clean() const;
  std::size_t differing() const;
};

/// `recording_sd`: bootstrap_sd of the recording; one ObservableSet and bootstrap sd per replica
/// (at least one). Items are matched by position (all from compute_observables with the same options).
dem::Result<Located> locate(const ObservableSet& recording, const std::vector<double>& recording_sd,
                            const std::vector<ObservableSet>& replicas,
                            const std::vector<std::vector<double>>& replica_sd, double z_threshold);

/// located.csv: one row per observable and band (spreadsheet and plot readable).
dem::Status write_located_csv(const Located& l, const std::string& path);

}  // namespace diagnose
