#include <string>

#include "dem/world.hpp"

namespace dem {

std::string build_info() {
  return std::string("dem ") + DEM_VERSION_STRING + "; " + DEM_COMPILER_STRING + "; baseline -march=" +
         DEM_BASELINE_MARCH_STRING + "; double precision; -ffp-contract=off; kernel paths: reference";
}

}  // namespace dem
