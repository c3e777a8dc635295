#include "contact_slots.hpp"

#include <algorithm>
#include <cmath>

namespace dem::detail {

void CandidateSlots::resize(std::size_t n) {
  a.resize(n);
  b.resize(n);
  law.resize(n);
  key.resize(n);
  row.assign(n, -1);
}

kernels::CandidateColumns CandidateSlots::columns() { return {a.data(), b.data(), row.data(), law.data()}; }

void LiveContacts::begin(std::uint32_t pa, std::uint32_t pb, std::uint32_t pair_law, std::uint64_t contact_key,
                         std::uint32_t candidate, std::uint64_t step) {
  a.push_back(pa);
  b.push_back(pb);
  law.push_back(pair_law);
  key.push_back(contact_key);
  slot.push_back(candidate);
  contact_id.push_back(0);  // assigned after the step, in key order
  start_step.push_back(step);
  frozen_x.push_back(0.0);
  frozen_y.push_back(0.0);
  frozen_z.push_back(0.0);
  tunnelled.push_back(0);
#define DEM_ROW_X(name, role, initial, what) name.push_back(initial);
  DEM_LAW_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
}

void LiveContacts::sort_by_particles(const std::uint32_t* groups) {
  const std::size_t n = size();
  std::vector<std::uint64_t> order(n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::uint64_t lo = a[r] < b[r] ? a[r] : b[r];
    order[r] = (lo << 32) | r;  // unique: ties keep their current order
  }
  if (groups == nullptr) {
    std::sort(order.begin(), order.end());
  } else {  // the rows of each law group together, each group by particles
    std::stable_sort(order.begin(), order.end());
    std::stable_sort(order.begin(), order.end(), [&](std::uint64_t x, std::uint64_t y) {
      return groups[law[x & 0xffffffffu]] < groups[law[y & 0xffffffffu]];
    });
  }
  for_each_column([&](auto& col) {
    auto copy = col;
    for (std::size_t r = 0; r < n; ++r) col[r] = copy[order[r] & 0xffffffffu];
  });
}

kernels::ContactColumns LiveContacts::columns() {
  kernels::ContactColumns c;
  c.a = a.data();
  c.b = b.data();
  c.law = law.data();
#define DEM_ROW_X(name, role, initial, what) c.name = name.data();
  DEM_LAW_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
  return c;
}

}  // namespace dem::detail
