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
  AlignedVector<double> gap;         ///< pair slots: centre distance - r_a - r_b at the rebuild [m]
  [[nodiscard]] std::size_t size() const { return key.size(); }
  void resize(std::size_t n);
  kernels::CandidateColumns columns();
};

struct LiveContacts {
  // the columns of contact_row_columns.hpp: the core's, then the law's doubles
#define DEM_ROW_X(type, name, what) AlignedVector<type> name;
  DEM_CORE_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
#define DEM_ROW_X(name, role, initial, what) AlignedVector<double> name;
  DEM_LAW_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X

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
  /// Reorders the rows by their particles' memory indices (the lower of a and b), so that the
  /// law's gathers walk the particle columns forward; with `groups` (per law index, may be null)
  /// first by the group of the row's law (its models: each group is then one run of the law
  /// passes). Row order never changes a result's bits.
  void sort_by_particles(const std::uint32_t* groups);
  /// sort_by_particles' order (new row -> old row), for a caller that permutes the columns itself
  std::vector<std::uint32_t> particle_order(const std::uint32_t* groups) const;

  /// Every column, in the lists' order (the state file's order).
  template <class F>
  void for_each_column(F&& f) {
#define DEM_ROW_X(type, name, what) f(name);
    DEM_CORE_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
#define DEM_ROW_X(name, role, initial, what) f(name);
    DEM_LAW_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
  }
  /// Calls f(name, column) for every column, in for_each_column's order.
  template <class F>
  void for_each_named_column(F&& f) {
#define DEM_ROW_X(type, name, what) f(#name, name);
    DEM_CORE_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
#define DEM_ROW_X(name, role, initial, what) f(#name, name);
    DEM_LAW_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
  }
};

}  // namespace dem::detail
