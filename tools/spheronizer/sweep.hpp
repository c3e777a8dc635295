// The seed's parameter study: REF and the twelve +/- variations of Table 2, each a run into
// DIR/<case>/, resumable (a finished case is kept; a stopped one continues from its restart),
// cheapest first, then Tables 3-4 with our values beside the seed's and the directions of change.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <dem/status.hpp>

#include "config.hpp"

namespace spheronizer {

struct SweepCase {
  std::string name;                   ///< REF, ROT+, ROT-, ... as in the seed's tables
  std::vector<std::string> settings;  ///< --set assignments over REF
};

/// REF and the twelve Table 2 variations (PS is the radius).
const std::vector<SweepCase>& table2_cases();

/// Relative cost of a case: particles x steps per simulated second (REF = 1).
double relative_cost(const Config& c, const Config& ref);

/// Runs the cases named in `only` (all if empty) into out_dir and writes table3.csv, table4.csv
/// and directions.csv from every case that has a summary.json.
dem::Status sweep(const Config& base, const std::string& out_dir, const std::vector<std::string>& only,
                  const std::function<void(const std::string&)>& progress);

}  // namespace spheronizer
