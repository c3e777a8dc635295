// The passes for one instruction set (avx2); only this file carries its ISA flags, and
// everything it defines lives in dem::kernels::avx2 (no inline code shared with other ISAs).
// -ffp-contract=off keeps FMA out even where the ISA has it: the bits equal the reference.
#include <cstddef>
#include <cstdint>

#include <immintrin.h>
#include <xsimd/xsimd.hpp>

#include "kernel_table.hpp"

namespace dem::kernels {
namespace avx2 {
#include "scalar_ops.inl"
#include "simd_ops.inl"
#include "laws/all.inl"
#include "contact_passes.inl"
constexpr KernelTable kTable = make_table<BatchPolicy<xsimd::fma3<xsimd::avx2>>>("avx2");
}  // namespace avx2

const KernelTable* avx2_table() { return &avx2::kTable; }

}  // namespace dem::kernels
