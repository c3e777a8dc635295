// Candidate contacts and their history as structure-of-arrays. One slot per candidate pair (or
// particle-wall feature) within the search range; a slot's contact is live while overlap > 0.
// History (delta_max, tangential spring, statistics) lives exactly as long as the contact and is
// carried across neighbour rebuilds and re-sorts by the slot's key (stable ids), never by index.
#pragma once
#include <cstdint>
#include <vector>

#include "aligned_vector.hpp"
#include "pass_args.hpp"

namespace dem::detail {

struct ContactSlots {
  // ---- identity (set at rebuild) ----
  AlignedVector<std::uint32_t> a;    ///< particle index (memory order)
  AlignedVector<std::uint32_t> b;    ///< partner particle index, or wall index for wall slots
  AlignedVector<std::uint32_t> law;  ///< index into the law table
  AlignedVector<std::uint64_t> key;  ///< pair: id_lo << 32 | id_hi; wall: id << 32 | wall << 24 | feature
  // ---- history (lives while the contact lives) ----
  AlignedVector<std::uint8_t> active;  ///< overlap > 0 at the last evaluation
  AlignedVector<std::uint64_t> contact_id;
  AlignedVector<double> overlap_max;                  ///< delta_max [m]
  AlignedVector<double> spring_x, spring_y, spring_z;  ///< tangential spring displacement [m]
  AlignedVector<std::uint64_t> start_step;
  AlignedVector<double> max_normal_force;  ///< [N]
  AlignedVector<double> impact_speed;      ///< normal approach speed at first touch [m/s]
  AlignedVector<double> work;              ///< work taken out by the contact force [J]
  // ---- outputs of the last evaluation (valid where active) ----
  AlignedVector<double> overlap;         ///< [m]
  AlignedVector<double> nx, ny, nz;      ///< unit normal a -> b
  AlignedVector<double> normal_force;    ///< [N]
  AlignedVector<double> fa_x, fa_y, fa_z;  ///< total contact force on a [N]
  AlignedVector<double> ta_x, ta_y, ta_z;  ///< torque on a [N m]
  AlignedVector<double> tb_x, tb_y, tb_z;  ///< torque on b (pair slots) [N m]
  AlignedVector<double> vr_x, vr_y, vr_z;  ///< v_a - v_b at the contact point [m/s]

  [[nodiscard]] std::size_t size() const { return key.size(); }
  void resize(std::size_t n);
  /// Raw column pointers for the passes.
  kernels::SlotColumns columns();
  /// Copies the history of slot `from` of `src` into slot `to` of this.
  void copy_history(std::size_t to, const ContactSlots& src, std::size_t from);
};

/// Per-particle adjacency (CSR) of pair slots, sorted by partner id; entries are slot << 1 | role
/// (role 1 = the particle is `b`). Built at each rebuild; used to carry history by key.
struct Adjacency {
  std::vector<std::uint32_t> start;  ///< size n + 1
  std::vector<std::uint32_t> entry;
};

}  // namespace dem::detail
