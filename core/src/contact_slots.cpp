#include "contact_slots.hpp"

namespace dem::detail {

void ContactSlots::resize(std::size_t n) {
  a.resize(n); b.resize(n); law.resize(n); key.resize(n);
  active.assign(n, 0); contact_id.resize(n); overlap_max.resize(n);
  spring_x.resize(n); spring_y.resize(n); spring_z.resize(n);
  start_step.resize(n); max_normal_force.resize(n); impact_speed.resize(n); work.resize(n);
  overlap.resize(n); nx.resize(n); ny.resize(n); nz.resize(n); normal_force.resize(n);
  fa_x.resize(n); fa_y.resize(n); fa_z.resize(n);
  ta_x.resize(n); ta_y.resize(n); ta_z.resize(n);
  tb_x.resize(n); tb_y.resize(n); tb_z.resize(n);
  vr_x.resize(n); vr_y.resize(n); vr_z.resize(n);
}

kernels::SlotColumns ContactSlots::columns() {
  return {a.data(),        b.data(),          law.data(),     active.data(),   overlap_max.data(),
          spring_x.data(), spring_y.data(),   spring_z.data(), start_step.data(), max_normal_force.data(),
          impact_speed.data(), work.data(),   overlap.data(), nx.data(),       ny.data(),
          nz.data(),       normal_force.data(), fa_x.data(),  fa_y.data(),     fa_z.data(),
          ta_x.data(),     ta_y.data(),       ta_z.data(),    tb_x.data(),     tb_y.data(),
          tb_z.data(),     vr_x.data(),       vr_y.data(),    vr_z.data()};
}

void ContactSlots::copy_history(std::size_t to, const ContactSlots& s, std::size_t from) {
  active[to] = s.active[from];
  contact_id[to] = s.contact_id[from];
  overlap_max[to] = s.overlap_max[from];
  spring_x[to] = s.spring_x[from]; spring_y[to] = s.spring_y[from]; spring_z[to] = s.spring_z[from];
  start_step[to] = s.start_step[from];
  max_normal_force[to] = s.max_normal_force[from];
  impact_speed[to] = s.impact_speed[from];
  work[to] = s.work[from];
  overlap[to] = s.overlap[from];
  nx[to] = s.nx[from]; ny[to] = s.ny[from]; nz[to] = s.nz[from];
  normal_force[to] = s.normal_force[from];
  fa_x[to] = s.fa_x[from]; fa_y[to] = s.fa_y[from]; fa_z[to] = s.fa_z[from];
  ta_x[to] = s.ta_x[from]; ta_y[to] = s.ta_y[from]; ta_z[to] = s.ta_z[from];
  tb_x[to] = s.tb_x[from]; tb_y[to] = s.tb_y[from]; tb_z[to] = s.tb_z[from];
  vr_x[to] = s.vr_x[from]; vr_y[to] = s.vr_y[from]; vr_z[to] = s.vr_z[from];
}

}  // namespace dem::detail
