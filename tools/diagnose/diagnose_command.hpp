// `spheronizer diagnose` and `spheronizer record` (issue 18).
//   record:   the model's camera as a recording folder (camera.toml + tracks.csv or piv/): the
//             generator's core and a way to look at a model the way the lab's camera does.
//   diagnose: a recording against the model: the model's replicas recorded with the same camera,
//             every observable compared, where they differ (located.csv, diagnosis.json, report.md,
//             fig_located.png).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <dem/status.hpp>

namespace diagnose {

/// Runs the command named by args[0] ("record" or "diagnose") with the rest of its arguments;
/// progress goes to `progress`. Returns the process exit code (2: bad usage, 1: failed, 0: done).
int run_command(const std::vector<std::string>& args, const std::function<void(const std::string&)>& progress);

extern const char* kDiagnoseUsage;

}  // namespace diagnose
