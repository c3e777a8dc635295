// Candidates and live contacts as structure-of-arrays.
//   CandidateSlots: every pair (or particle-wall) within r_a + r_b + range + skin, rebuilt with
//     the neighbour list; `row` links a touching slot to its live contact.
//   LiveContacts: one dense row per contact (overlap > 0), from first touch to separation. Its
//     history (delta_max, tangential spring, statistics) lives exactly as long as the contact,
//     across rebuilds and re-sorts: a rebuild re-links rows to new slots by key (stable ids).
#pragma once
#include <cstdint>
#include <vector>

#include "aligned_vector.hpp"
#include "pass_args.hpp"

namespace dem::detail {

struct CandidateSlots {
  AlignedVector<std::uint32_t> a;    ///< particle index (memory order); a has the lower stable id
  AlignedVector<std::uint32_t> b;    ///< partner particle index, or wall index for wall slots
  AlignedVector<std::uint32_t> law;  ///< index into the law table
  AlignedVector<std::uint64_t> key;  ///< pair: id_lo << 32 | id_hi; wall: id << 32 | wall << 24 | feature
  AlignedVector<std::int32_t> row;   ///< live contact row, -1 if not touching
  [[nodiscard]] std::size_t size() const { return key.size(); }
  void resize(std::size_t n);
  kernels::CandidateColumns columns();
};

struct LiveContacts {
  AlignedVector<std::uint32_t> a, b, law;  ///< as the slot's (memory indices refreshed at rebuilds)
  AlignedVector<std::uint64_t> key;
  AlignedVector<std::uint32_t> slot;  ///< its candidate slot
  AlignedVector<std::uint64_t> contact_id, start_step;
  AlignedVector<double> overlap_max;                   ///< delta_max [m]
  AlignedVector<double> spring_x, spring_y, spring_z;  ///< tangential spring [m]
  AlignedVector<double> max_normal_force;              ///< [N]
  AlignedVector<double> impact_speed;  ///< approach speed at first touch [m/s] (NaN until the first law)
  AlignedVector<double> work;          ///< work taken out by the contact force so far [J]
  AlignedVector<double> force_time;    ///< time with a non-zero normal force so far [s]
  AlignedVector<double> impulse;       ///< normal impulse so far [N s]
  AlignedVector<double> overlap, nx, ny, nz, normal_force;  ///< last evaluation: [m], a -> b, [N]
  AlignedVector<double> fa_x, fa_y, fa_z;                   ///< total contact force on a [N]
  AlignedVector<double> ta_x, ta_y, ta_z;                   ///< torque on a [N m]
  AlignedVector<double> tb_x, tb_y, tb_z;                   ///< torque on b (pairs) [N m]
  AlignedVector<double> vr_x, vr_y, vr_z;                   ///< v_a - v_b at the contact point [m/s]
  AlignedVector<double> peak_x, peak_y, peak_z;             ///< contact point where F_n peaked so far [m]
  // multi-feature walls (the hatched plate): geometry found by the plate filter
  AlignedVector<double> uw_x, uw_y, uw_z;              ///< wall surface velocity at the contact point [m/s]
  AlignedVector<double> frozen_x, frozen_y, frozen_z;  ///< side frozen at first touch (plate frame)
  AlignedVector<std::uint8_t> tunnelled;               ///< the centre went past the feature's mid-plane

  [[nodiscard]] std::size_t size() const { return key.size(); }
  /// Appends a fresh contact for slot s of c, starting at `step`.
  void begin(const CandidateSlots& c, std::uint32_t s, std::uint64_t step) {
    begin(c.a[s], c.b[s], c.law[s], c.key[s], s, step);
  }
  /// Appends a fresh contact of particle `pa` with `pb` (particle or wall), its law, key and slot.
  void begin(std::uint32_t pa, std::uint32_t pb, std::uint32_t pair_law, std::uint64_t contact_key,
             std::uint32_t candidate, std::uint64_t step);
  /// Removes the given rows (ascending, unique): each is overwritten by the current last row,
  /// so the work is proportional to the removed rows. Calls moved(from, to) for every move.
  template <class Moved>
  void remove_rows(const std::vector<std::uint32_t>& ascending, Moved moved) {
    for (std::size_t k = ascending.size(); k-- > 0;) {  // descending: the last row is never pending
      const std::size_t r = ascending[k], last = size() - 1;
      if (r != last) {
        for_each_column([&](auto& col) { col[r] = col[last]; });
        moved(last, r);
      }
      for_each_column([&](auto& col) { col.pop_back(); });
    }
  }
  kernels::ContactColumns columns();
  /// Reorders the rows by their particles' memory indices (min(a, b), then max), so that the law's
  /// gathers walk the particle columns forward. Row order never changes a result's bits.
  void sort_by_particles();

  template <class F>
  void for_each_column(F&& f) {
    f(a);
    f(b);
    f(law);
    f(key);
    f(slot);
    f(contact_id);
    f(start_step);
    f(tunnelled);
    for (auto* c : {&overlap_max, &spring_x, &spring_y,     &spring_z,     &max_normal_force,
                    &force_time,  &impulse,  &impact_speed, &work,         &overlap,
                    &nx,          &ny,       &nz,           &normal_force, &fa_x,
                    &fa_y,        &fa_z,     &ta_x,         &ta_y,         &ta_z,
                    &tb_x,        &tb_y,     &tb_z,         &vr_x,         &vr_y,
                    &vr_z,        &peak_x,   &peak_y,       &peak_z,       &uw_x,
                    &uw_y,        &uw_z,     &frozen_x,     &frozen_y,     &frozen_z})
      f(*c);
  }
};

/// Per-particle CSR of the pair slots in which the particle is `a` (the lower stable id), in slot
/// order. Built at each rebuild; used to re-link rows by key.
struct Adjacency {
  std::vector<std::uint32_t> start;  ///< size n + 1
  std::vector<std::uint32_t> entry;
};

}  // namespace dem::detail
