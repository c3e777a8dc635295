// The whole diagnosis of a recording against a model (issue 18, parts 2-5):
//  1. locate: the model's packings (full runs) with the recording's camera, every observable
//     compared (locate.hpp); a clean recording stops here and nothing is named;
//  2. explain: from packing 1's state at its first frame, the baseline continued and one branch per
//     candidate effect (a size spread: a new filling), each candidate's signature, the ranking
//     (explain.hpp);
//  3. model and show: the leading candidate (or pair) fitted with real branches on the first half
//     of the recording's frames, its misfit before and after on the second half (frames the fit
//     did not use), the improved model as TOML, before/after tables for the figures;
//  4. diagnosis.json, report.md, CSVs and figures into the output folder.
#pragma once
#include <functional>
#include <string>

#include <dem/status.hpp>

#include "config.hpp"
#include "recording.hpp"

namespace diagnose {

struct DiagnosisOptions {
  std::string out = "out/diagnosis";
  std::string model_path;  ///< for the report
  int replicas = 3;
  double z_threshold = 4.0;
  double band_mm = 5.0;
  double budget_min = 30.0;
  double relax_s = 0.4;  ///< a branch runs this long before its frames (the flow adapts to the effect)
  bool explain = true;   ///< false: locate only
  std::function<void(const std::string&)> progress;
};

/// Runs it; the model's process is the recording's already (apply_recording_process), `notes`
/// the lines saying where it differed.
dem::Status run_diagnosis(const Recording& rec, const spheronizer::Config& model, const std::vector<std::string>& notes,
                          const DiagnosisOptions& o);

}  // namespace diagnose
