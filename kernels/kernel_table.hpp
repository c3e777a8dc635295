// The per-ISA kernel tables and the run-time choice between them.
#pragma once
#include <string>

#include "pass_args.hpp"

namespace dem::kernels {

enum class Isa { reference = 0, sse2 = 1, avx2 = 2, avx512 = 3 };

const KernelTable* reference_table();
const KernelTable* sse2_table();
const KernelTable* avx2_table();
const KernelTable* avx512_table();

/// The best ISA this CPU and OS support (__builtin_cpu_supports checks OS register state too).
Isa best_supported_isa();
const char* isa_name(Isa isa);
/// Parses "reference" | "sse2" | "avx2" | "avx512"; false if unknown.
bool parse_isa(const std::string& text, Isa& out);
const KernelTable* table_for(Isa isa);

}  // namespace dem::kernels
