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
  // (lower particle index << 32 | row): unique, so ties keep their current order
  auto key = [&](std::size_t r) -> std::uint64_t { return std::uint64_t{a[r] < b[r] ? a[r] : b[r]} << 32 | r; };
  std::vector<std::uint32_t> from(n);
  if (groups == nullptr) {
    std::vector<std::uint64_t> order(n);
    for (std::size_t r = 0; r < n; ++r) order[r] = key(r);
    std::sort(order.begin(), order.end());
    for (std::size_t r = 0; r < n; ++r) from[r] = static_cast<std::uint32_t>(order[r] & 0xffffffffu);
  } else {  // the rows of each law group together, each group by particles
    std::vector<std::pair<std::uint32_t, std::uint64_t>> order(n);
    for (std::size_t r = 0; r < n; ++r) order[r] = {groups[law[r]], key(r)};
    std::sort(order.begin(), order.end());
    for (std::size_t r = 0; r < n; ++r) from[r] = static_cast<std::uint32_t>(order[r].second & 0xffffffffu);
  }
  for_each_column([&](auto& col) {
    auto copy = col;
    for (std::size_t r = 0; r < n; ++r) col[r] = copy[from[r]];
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
