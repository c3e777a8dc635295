// The world the restart fuzz target reads states into, and its seed generator writes them from:
// the spheronizer's vessel (hatched plate, cylinder, lid; two materials) at a few grams of load.
// The restart format is World::write_state's; a new field there needs nothing here (the seeds are
// written by the current code at every fuzz run, see CMakeLists.txt).
#pragma once
#include "config.hpp"
#include "run.hpp"

namespace dem::fuzz {

inline spheronizer::Config restart_config(double load_g = 1.0) {
  spheronizer::Config c;
  c.load_kg = 1e-3 * load_g;
  c.threads = 1;
  return c;
}

}  // namespace dem::fuzz
