// World::Impl: who owns what. The world owns the particle store, the two slot sets (pairs,
// walls), the per-particle adjacency, the walls, the law table and the scheduler.
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "contact_slots.hpp"
#include "dem/world.hpp"
#include "neighbour_search.hpp"
#include "particle_store.hpp"
#include "kernel_table.hpp"

namespace dem {

struct WallRecord {
  kernels::WallGeometry at_rest;  ///< geometry at t = 0 (point = reference point)
  MaterialId material;
};

struct World::Impl {
  WorldConfig config;
  double dt = 0.0;               ///< resolved time step [s], 0 until resolved
  double skin = 0.0;             ///< resolved skin [m]
  std::uint64_t step = 0;

  std::vector<MaterialDef> materials;
  std::vector<ContactLaw> pair_laws;         ///< nmat x nmat, symmetric
  std::vector<kernels::LawRecord> law_table;  ///< same layout, precomputed
  std::vector<WallRecord> walls;
  std::vector<kernels::WallGeometry> walls_now;  ///< at the current time

  detail::ParticleStore store;
  detail::ContactSlots pair_slots, wall_slots;
  detail::Adjacency pair_adjacency;  ///< static per rebuild, for carrying history
  /// Wall slots are wall-major; each chunk is one wall's slots, at most one block long.
  struct WallChunk {
    std::uint32_t wall;
    std::size_t begin, end;
  };
  std::vector<WallChunk> wall_chunks;
  /// Per-block outputs of the filters: touching slots, begun and ended contacts.
  struct BlockLists {
    std::vector<std::uint32_t> touching, began, ended;
    std::size_t n_touching = 0, n_began = 0, n_ended = 0;
  };
  std::vector<BlockLists> pair_blocks, wall_blocks;
  /// Per-step contact adjacency of touching slots: entries slot << 2 | tag (0 pair as a,
  /// 1 pair as b, 2 wall), each particle's entries sorted by partner id, then wall key.
  std::vector<std::uint32_t> touch_start, touch_entry, scratch_fill;
  const kernels::KernelTable* kernels = nullptr;
  kernels::Isa isa = kernels::Isa::reference;
  detail::CellGrid grid;
  std::vector<std::int64_t> index_of_id;  ///< stable id -> memory index, -1 when gone
  std::uint32_t next_particle_id = 0;
  std::uint64_t next_contact_id = 1;

  std::vector<LostParticle> lost;
  std::vector<Observer> observers;
  std::vector<std::string> warnings;
  std::vector<ContactEvent> events;  ///< of the current step, sorted
  PhaseTimes phase;

  bool forces_valid = false;
  bool rebuild_needed = true;
  bool tables_dirty = true;
  std::uint64_t rebuild_step = 0;      ///< step of the last neighbour rebuild

  std::unique_ptr<tbb::task_arena> arena;

  // ---- world_step.cpp ----
  Status prepare();                     ///< resolve dt, tables, first forces
  Status step_once();
  bool kick(double half_dt);           ///< true if a velocity became non-finite
  void sum_contact_forces();
  double drift_and_max_displacement2(); ///< returns max |x - x_ref|^2
  void evaluate_forces();
  Status check_finite();
  template <class F>
  void for_blocks(std::size_t n, std::size_t block, F&& f);

  // ---- world_contacts.cpp ----
  void rebuild();                       ///< re-sort, remove lost, candidates, carry history
  void update_walls_now();
  void finish_events();                 ///< ids for new contacts, sorted event list
  ContactView view_of(const detail::ContactSlots& s, std::size_t i, bool wall) const;

  // ---- tables and checks ----
  Status rebuild_law_table();
  double quarter_period_min() const;  ///< stiffest quarter-period over pairs and smallest particle
  Status check_time_step();
};

}  // namespace dem
