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
  gap.resize(n);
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

std::vector<std::uint32_t> LiveContacts::particle_order(const std::uint32_t* groups) const {
  // Stable counting sorts (ties keep their current order): by the lower particle index of each
  // row, then, with groups, by the group of the row's law. O(rows + particles).
  const std::size_t n = size();
  std::uint32_t lowest_end = 0;  // 1 + the largest lower index
  for (std::size_t r = 0; r < n; ++r) lowest_end = std::max(lowest_end, std::min(a[r], b[r]) + 1);
  std::vector<std::uint32_t> start(static_cast<std::size_t>(lowest_end) + 1, 0), from(n);
  for (std::size_t r = 0; r < n; ++r) ++start[std::min(a[r], b[r]) + 1];
  for (std::size_t i = 0; i + 1 < start.size(); ++i) start[i + 1] += start[i];
  for (std::size_t r = 0; r < n; ++r) from[start[std::min(a[r], b[r])]++] = static_cast<std::uint32_t>(r);
  if (groups == nullptr) return from;
  std::uint32_t group_end = 0;
  for (std::size_t r = 0; r < n; ++r) group_end = std::max(group_end, groups[law[r]] + 1);
  std::vector<std::uint32_t> at(static_cast<std::size_t>(group_end) + 1, 0), by_group(n);
  for (std::size_t r = 0; r < n; ++r) ++at[groups[law[r]] + 1];
  for (std::size_t g = 0; g + 1 < at.size(); ++g) at[g + 1] += at[g];
  for (std::uint32_t r : from) by_group[at[groups[law[r]]]++] = r;
  return by_group;
}

void LiveContacts::sort_by_particles(const std::uint32_t* groups) {
  const std::vector<std::uint32_t> from = particle_order(groups);
  const std::size_t n = from.size();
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
