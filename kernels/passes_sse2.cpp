// The passes for one instruction set (sse2); only this file carries its ISA flags, and
// everything it defines lives in dem::kernels::sse2 (no inline code shared with other ISAs).
// -ffp-contract=off keeps FMA out even where the ISA has it: the bits equal the reference.
#include <cstddef>
#include <cstdint>

#include <immintrin.h>
#include <xsimd/xsimd.hpp>

#include "kernel_table.hpp"

namespace dem::kernels {
namespace sse2 {
#include "scalar_ops.inl"
#include "simd_ops.inl"
#include "laws/all.inl"
#include "contact_passes.inl"
constexpr KernelTable kTable = make_table<BatchPolicy<xsimd::sse2>>("sse2");
}  // namespace sse2

const KernelTable* sse2_table() { return &sse2::kTable; }

}  // namespace dem::kernels
