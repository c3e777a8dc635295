#include <string>

#include <cstdlib>

#include "dem/world.hpp"
#include "kernel_table.hpp"

namespace dem {

std::string build_info() {
  return std::string("dem ") + DEM_VERSION_STRING + "; " + DEM_COMPILER_STRING +
         "; baseline -march=" + DEM_BASELINE_MARCH_STRING +
         "; double precision; -ffp-contract=off; kernel paths compiled: reference sse2 avx2 avx512" +
         "; CPU supports up to: " + kernels::isa_name(kernels::best_supported_isa()) +
         "; DEM_ISA=" + (std::getenv("DEM_ISA") ? std::getenv("DEM_ISA") : "(unset)");
}

}  // namespace dem
