#include "kernel_table.hpp"

namespace dem::kernels {

Isa best_supported_isa() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512cd"))
    return Isa::avx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return Isa::avx2;
  if (__builtin_cpu_supports("sse2")) return Isa::sse2;
  return Isa::reference;
}

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::reference:
      return "reference";
    case Isa::sse2:
      return "sse2";
    case Isa::avx2:
      return "avx2";
    case Isa::avx512:
      return "avx512";
  }
  return "?";
}

bool parse_isa(const std::string& text, Isa& out) {
  for (Isa i : {Isa::reference, Isa::sse2, Isa::avx2, Isa::avx512})
    if (text == isa_name(i)) {
      out = i;
      return true;
    }
  return false;
}

const KernelTable* table_for(Isa isa) {
  switch (isa) {
    case Isa::reference:
      return reference_table();
    case Isa::sse2:
      return sse2_table();
    case Isa::avx2:
      return avx2_table();
    case Isa::avx512:
      return avx512_table();
  }
  return reference_table();
}

}  // namespace dem::kernels
