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

kernels::CandidateColumns CandidateSlots::columns() { return {a.data(), b.data(), row.data()}; }

void LiveContacts::begin(std::uint32_t pa, std::uint32_t pb, std::uint32_t pair_law, std::uint64_t contact_key,
                         std::uint32_t candidate, std::uint64_t step) {
  a.push_back(pa);
  b.push_back(pb);
  law.push_back(pair_law);
  key.push_back(contact_key);
  slot.push_back(candidate);
  contact_id.push_back(0);  // assigned after the step, in key order
  start_step.push_back(step);
  for (auto* col : {&overlap_max, &spring_x, &spring_y,     &spring_z, &max_normal_force,
                    &force_time,  &impulse,  &work,         &overlap,  &nx,
                    &ny,          &nz,       &normal_force, &fa_x,     &fa_y,
                    &fa_z,        &ta_x,     &ta_y,         &ta_z,     &tb_x,
                    &tb_y,        &tb_z,     &vr_x,         &vr_y,     &vr_z,
                    &peak_x,      &peak_y,   &peak_z,       &uw_x,     &uw_y,
                    &uw_z,        &frozen_x, &frozen_y,     &frozen_z})
    col->push_back(0.0);
  tunnelled.push_back(0);
  impact_speed.push_back(std::nan(""));  // set by the first law evaluation
}

void LiveContacts::sort_by_particles() {
  const std::size_t n = size();
  std::vector<std::uint64_t> order(n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::uint64_t lo = a[r] < b[r] ? a[r] : b[r], hi = a[r] < b[r] ? b[r] : a[r];
    (void)hi;
    order[r] = (lo << 32) | r;  // unique: ties keep their current order
  }
  std::sort(order.begin(), order.end());
  for_each_column([&](auto& col) {
    auto copy = col;
    for (std::size_t r = 0; r < n; ++r) col[r] = copy[order[r] & 0xffffffffu];
  });
}

kernels::ContactColumns LiveContacts::columns() {
  return {a.data(),
          b.data(),
          law.data(),
          overlap_max.data(),
          spring_x.data(),
          spring_y.data(),
          spring_z.data(),
          max_normal_force.data(),
          impact_speed.data(),
          work.data(),
          force_time.data(),
          impulse.data(),
          overlap.data(),
          nx.data(),
          ny.data(),
          nz.data(),
          normal_force.data(),
          fa_x.data(),
          fa_y.data(),
          fa_z.data(),
          ta_x.data(),
          ta_y.data(),
          ta_z.data(),
          tb_x.data(),
          tb_y.data(),
          tb_z.data(),
          vr_x.data(),
          vr_y.data(),
          vr_z.data(),
          peak_x.data(),
          peak_y.data(),
          peak_z.data(),
          uw_x.data(),
          uw_y.data(),
          uw_z.data()};
}

}  // namespace dem::detail
