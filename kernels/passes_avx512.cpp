// The passes for one instruction set (avx512); only this file carries its ISA flags, and
// everything it defines lives in dem::kernels::avx512 (no inline code shared with other ISAs).
// -ffp-contract=off keeps FMA out even where the ISA has it: the bits equal the reference.
#include <cstddef>
#include <cstdint>

#include <immintrin.h>
#include <xsimd/xsimd.hpp>

#include "kernel_table.hpp"

namespace dem::kernels {
namespace avx512 {
#include "scalar_ops.inl"
#include "simd_ops.inl"
#include "laws/all.inl"
#include "contact_passes.inl"
constexpr KernelTable kTable = make_table<BatchPolicy<xsimd::avx512bw>>("avx512");
}  // namespace avx512

const KernelTable* avx512_table() { return &avx512::kTable; }

}  // namespace dem::kernels
