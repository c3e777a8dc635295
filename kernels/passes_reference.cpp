// The reference passes: plain scalar code, one contact at a time, in list order. The regression
// oracle of every wide path: those must reproduce these bits.
#include <cstddef>
#include <cstdint>

#include "kernel_table.hpp"

namespace dem::kernels {
namespace reference {
#include "scalar_ops.inl"
#include "laws/all.inl"
#include "contact_passes.inl"
constexpr KernelTable kTable = make_table<ScalarPolicy>("reference");
}  // namespace reference

const KernelTable* reference_table() { return &reference::kTable; }

WallTouch wall_touch_reference(const WallGeometry& w, double x, double y, double z, double r, double margin) {
  const reference::WallLanes<reference::ScalarPolicy> lanes(&w, 0u);
  const auto t = reference::wall_touch<reference::ScalarPolicy>(lanes, x, y, z, r, margin);
  return {t.overlap, t.nx, t.ny, t.nz};
}

}  // namespace dem::kernels
