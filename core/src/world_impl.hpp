// World::Impl: who owns what. The world owns the particle store, the candidate slots and live
// contact rows (pairs, walls), the walls, the law table, the kernel table and the scheduler.
#pragma once
#include <array>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "contact_lists.hpp"
#include "contact_slots.hpp"
#include "feature_wall.hpp"
#include "dem/world.hpp"
#include "kernel_table.hpp"
#include "neighbour_search.hpp"
#include "particle_store.hpp"

namespace dem {

struct WallRecord {
  kernels::WallGeometry at_rest;  ///< geometry at t = 0 (point = reference point)
  MaterialId material;
};

struct World::Impl {
  // Fixed data ranges of the parallel passes (never thread shares): no bit depends on them or on
  // the thread count. Particle blocks are multiples of every SIMD width.
  static constexpr std::size_t kParticleBlock = 2048;  ///< kick, drift, contact sums
  static constexpr std::size_t kSlotBlock = 4096;      ///< candidate filters
  static constexpr std::size_t kChunk = 8192;          ///< rows per chunk of the sums' bucketing
  static constexpr std::size_t kRowRelinkBlock = 512;  ///< rows per block of the rebuild's re-linking
  WorldConfig config;
  double dt = 0.0;    ///< resolved time step [s], 0 until resolved
  double skin = 0.0;  ///< resolved skin [m]
  /// the skin frame (WorldConfig::skin_frame_axis): on when the axis is non-zero, its unit axis
  bool skin_frame_on = false;
  double skin_frame_n[3] = {0.0, 0.0, 0.0};
  /// turn rate of the skin frame since the last rebuild [rad/s]
  double skin_frame_omega = 0.0;
  /// the rate that best fits the particles' motion round the skin frame's axis (at a rebuild)
  void choose_skin_frame_omega();
  std::uint64_t step = 0;

  std::vector<MaterialDef> materials;
  std::vector<ContactLaw> pair_laws;          ///< nmat x nmat, symmetric
  std::vector<kernels::LawRecord> law_table;  ///< same layout, precomputed
  /// pairs whose two materials have different contact models and whose law was not set
  /// (set_contact_law): refused at the first advance if the pair can meet (no mixing rule)
  std::vector<std::uint8_t> unmixed_models;
  // the models (kernels/laws/models.hpp): law 0's when every law has the same three, and then
  // law_models is empty; else law_models holds each law's packed code (rows run grouped by it)
  std::uint32_t contact_model = kernels::kModel_walton_braun;
  std::uint32_t cohesion_model = kernels::kCohesion_none;
  std::uint32_t rolling_model = kernels::kRolling_none;
  std::vector<std::uint32_t> law_models;
  bool any_rolling = false, any_bridge = false, any_cohesion = false;  ///< some law has one
  double bridge_range = 0.0;  ///< the liquid bridges' largest rupture gap [m]: searched beyond touching
  /// the code rows are grouped by at a re-sort (its law's models; all 0 when they are the same)
  [[nodiscard]] const std::uint32_t* row_groups() const { return law_models.empty() ? nullptr : law_models.data(); }
  int hooke_iterations = 1;  ///< Newton steps of the hooke law's fifth root (from the size range)
  std::vector<WallRecord> walls;
  std::vector<kernels::WallGeometry> walls_now;  ///< at the current time

  detail::ParticleStore store;
  detail::CandidateSlots pair_slots, wall_slots;  ///< wall slots wall-major, particles ascending
  detail::LiveContacts pair_rows, wall_rows;
  /// the rebuild's re-linking: live pair rows by their first particle (CSR), each row's partner
  std::vector<std::uint32_t> relink_start, relink_row, relink_b;
  std::vector<std::uint32_t> wall_slot_start;  ///< first slot of each wall, size walls + 1
  /// Per-block outputs of the filters: slots that begin a contact, rows whose contact ended.
  struct BlockLists {
    std::vector<std::uint32_t> began, ended;
    std::size_t n_began = 0, n_ended = 0;
  };
  std::vector<BlockLists> pair_blocks, wall_blocks;
  std::size_t pair_rows_before = 0, wall_rows_before = 0;  ///< rows older than this step's begins
  /// Per-step contact sums (contact_sums.cpp): contact ends bucketed by particle block, then per
  /// block (in parallel) a CSR of entries row << 2 | tag sorted by partner id, then wall key.
  std::vector<std::uint32_t> touch_start;     ///< per particle block: first bucketed contact end
  std::vector<std::uint32_t> touch_particle;  ///< bucketed contact ends: their particle
  std::vector<std::uint32_t> touch_entry;     ///< their entries; then each block's sorted CSR
  /// each particle's live contacts in the sums' order, kept between rebuilds (contact_lists.hpp);
  /// when not valid, the sums make per-step lists (the bucketing above)
  detail::ContactLists lists;
  bool force_per_step_lists = false;  ///< tests: the per-step lists every step (the kept ones' oracle)
  /// the tag of a row list in the contact lists: 0 pairs (their b: 1), 2 analytic walls, 3 plates
  std::uint32_t list_tag(const detail::LiveContacts& rows) const {
    return &rows == &pair_rows ? 0u : &rows == &wall_rows ? 2u : 3u;
  }
  void lists_add_row(const detail::LiveContacts& rows, std::size_t r) {
    const std::uint32_t tag = list_tag(rows), e = static_cast<std::uint32_t>(r << 2);
    lists.insert(rows.a[r], e | tag, detail::ContactLists::order_key(tag, rows.key[r]));
    if (tag == 0u) lists.insert(rows.b[r], e | 1u, detail::ContactLists::order_key(1u, rows.key[r]));
  }
  void lists_drop_row(const detail::LiveContacts& rows, std::size_t r) {
    const std::uint32_t tag = list_tag(rows), e = static_cast<std::uint32_t>(r << 2);
    lists.erase(rows.a[r], e | tag);
    if (tag == 0u) lists.erase(rows.b[r], e | 1u);
  }
  /// after row `from` moved to `to` (its columns already at `to`)
  void lists_move_row(const detail::LiveContacts& rows, std::size_t from, std::size_t to) {
    const std::uint32_t tag = list_tag(rows), f = static_cast<std::uint32_t>(from << 2),
                        t = static_cast<std::uint32_t>(to << 2);
    lists.rename(rows.a[to], f | tag, t | tag);
    if (tag == 0u) lists.rename(rows.b[to], f | 1u, t | 1u);
  }
  void make_lists();  ///< from every live row (contact_sums.cpp)
  std::vector<std::uint8_t> scratch_flags;
  std::vector<std::uint64_t> scratch_keys;  ///< the rebuild's cell keys
  std::vector<std::uint32_t> scratch_rows;
  // ---- feature walls (world_feature_walls.cpp): hatched plates, meshes; one candidate per
  //      particle near such a wall, every touching feature its own contact ----
  std::vector<std::unique_ptr<detail::FeatureWall>> feature_walls;
  std::vector<std::int32_t> feature_wall_of;  ///< wall index -> feature wall, -1 for analytic walls
  struct FeatureCandidate {
    std::uint32_t particle, wall;
  };
  std::vector<FeatureCandidate> feature_candidates;  ///< particle-major, ascending
  detail::LiveContacts feature_rows;                 ///< slot = candidate index
  struct FeatureBegin {
    std::uint32_t candidate;
    detail::FeatureTouch touch;
    /// a history taken over from a live contact of the same particle (touch.inherit): the law's
    /// state that LIGGGHTS keeps per contact (delta_max, the tangential spring, the rolling spring)
    bool inherited = false;
    double history[7] = {0, 0, 0, 0, 0, 0, 0};  ///< kHandedOverHistory's columns, in its order
  };
  /// The law-state columns a handed-over contact takes with it (one list for reading and writing).
  static constexpr std::array<detail::AlignedVector<double> detail::LiveContacts::*, 7> kHandedOverHistory{
      &detail::LiveContacts::overlap_max, &detail::LiveContacts::spring_x,  &detail::LiveContacts::spring_y,
      &detail::LiveContacts::spring_z,    &detail::LiveContacts::rolling_x, &detail::LiveContacts::rolling_y,
      &detail::LiveContacts::rolling_z};
  struct FeatureBlock {
    std::vector<FeatureBegin> began;
    std::vector<std::uint32_t> ended;  ///< rows
    std::uint64_t tunnelled = 0;
  };
  std::vector<FeatureBlock> feature_blocks;
  std::vector<std::uint32_t> feature_row_start, feature_row_list;  ///< rows per candidate, this step
  std::size_t feature_rows_before = 0;
  OverlapStatistics overlaps;

  const kernels::KernelTable* kernels = nullptr;
  kernels::Isa isa = kernels::Isa::reference;

  detail::CellGrid grid;
  struct CellBlockPairs {  ///< one block of cells' candidate pairs (a, b, gap), in the sweep's order
    std::vector<std::uint32_t> a, b;
    std::vector<double> gap;
  };
  std::vector<CellBlockPairs> cell_block_pairs;
  /// The pair slots' gap bins, made at each rebuild: each cell block's slots are ordered by the
  /// bin of their gap at the rebuild (bin 0: touching; bin q >= 1: gap in [(q - 1) band, q band),
  /// the last open above), and `start` holds, per cell block, the first slot of each bin and the
  /// block's end (kGapBins + 1 entries per block). The pair filter runs only over the bins that
  /// can touch: a slot whose gap at the rebuild exceeds what two particles can have closed since
  /// neither touches nor is live, so the slots of every bin above that are never read.
  static constexpr std::size_t kGapBins = 8;
  struct PairGapBins {
    std::vector<std::size_t> start;
    double band = 0.0;  ///< [m] the bins' width; 0: one bin
  } pair_gap_bins;
  /// The slot ranges [first, last) the pair filter reads at this closable distance, ascending.
  void pair_filter_ranges(double closable, std::vector<std::pair<std::size_t, std::size_t>>& out) const;
  std::vector<std::pair<std::size_t, std::size_t>> pair_ranges;  ///< this step's, kept for its storage
  std::vector<std::int64_t> index_of_id;                         ///< stable id -> memory index, -1 when gone
  std::uint32_t next_particle_id = 0;
  /// ids of spheres added since the last check of new spheres (initial_check.cpp), which runs
  /// once at the next prepare(), after the neighbour rebuild and before the first forces
  std::vector<std::uint32_t> unchecked_particles;
  std::uint64_t next_contact_id = 1;

  std::vector<LostParticle> lost;
  /// particles marked by remove_particles, by stable id (empty until the first removal); the next
  /// removal pass (remove_leaving_particles) takes them out
  std::vector<std::uint8_t> removal_requested;
  bool removal_pending = false;
  std::uint64_t removed_count = 0;
  // ---- external loads (external_loads.cpp): 6 doubles per stable id (force, torque), each
  //      duration apart; empty until the first load of that duration ----
  std::vector<double> load_kept, load_next;
  bool any_kept_load = false, any_next_load = false;
  /// adds the loads to the block's contact sums and torques: kept + next (next not at set-up)
  void add_external_loads_to_sums(std::size_t begin, std::size_t end);
  /// removed or lost particles keep no load (their ids are never reused, so this is bookkeeping)
  void drop_loads(std::uint32_t id);
  // ---- observers: shared so that a callback may add or remove observers while it runs ----
  struct ObserverEntry {
    Observer observer;
    std::uint32_t id = 0;
    bool removed = false;
  };
  std::vector<std::shared_ptr<ObserverEntry>> observers;
  std::uint32_t next_observer_id = 0;
  /// f(entry) for the observers present now, in the order added; one added by a callback waits
  /// for the next call, one removed is skipped (and erased after the round)
  template <class F>
  void for_observers(F&& f) {
    const std::size_t n = observers.size();
    for (std::size_t k = 0; k < n && k < observers.size(); ++k) {
      const std::shared_ptr<ObserverEntry> e = observers[k];  // alive while its callback runs
      if (!e->removed) f(*e);
    }
    std::erase_if(observers, [](const std::shared_ptr<ObserverEntry>& e) { return e->removed; });
  }
  int threads = 1;         ///< the effective worker threads
  bool advancing = false;  ///< inside advance_steps (an advance from a callback is refused)
  void make_arena(int requested);
  // ---- contact views (contact_access.cpp): made at the first call after each change ----
  std::uint64_t contacts_version = 1;  ///< bumped by every force evaluation and every edit of rows
  mutable std::mutex views_mutex;
  mutable std::uint64_t views_version = 0;
  mutable std::vector<ContactView> views;
  mutable std::vector<std::uint32_t> views_start, views_index;  ///< per stable id: CSR into views
  void make_views() const;                                      ///< under views_mutex
  std::vector<std::string> warnings;
  std::vector<std::uint64_t> dropped_touches_seen;    ///< per feature wall, the count of the set-up checks
  std::vector<std::uint64_t> dropped_touches_warned;  ///< per feature wall, the count last warned of
  void report_dropped_touches();
  std::vector<ContactEvent> events;  ///< of the current step, sorted
  PhaseTimes phase;

  bool forces_valid = false;
  bool setting_up = false;  ///< inside the set-up force evaluation (no time passes)
  bool rebuild_needed = true;
  bool tables_dirty = true;
  std::uint64_t rebuild_step = 0;  ///< step of the last neighbour rebuild
  /// the most two particles can have closed a gap since the last rebuild [m] (the two largest
  /// displacements' sum and a rounding margin): the pair filter passes over slots that are wider
  double closable_since_rebuild = 0.0;
  static constexpr double kGapMargin = 1e-12;  ///< [m] added to closable_since_rebuild

  std::unique_ptr<tbb::task_arena> arena;

  // ---- world_step.cpp ----
  Status prepare();  ///< resolve dt, tables, first forces
  Status step_once();
  kernels::KickArgs kick_args(double half_dt, bool new_forces, std::size_t begin, std::size_t end);
  /// The opening half kick and the drift in one pass; returns the largest and the second largest
  /// |x - x_ref|^2 (+inf: a centre left the domain or is not finite).
  std::pair<double, double> kick_drift_and_largest_displacements2();
  bool evaluate_forces(bool then_kick = false);  ///< true if then_kick made a velocity non-finite
  /// Contact sums per particle in stable-id order (+ air drag); with then_kick, the closing half
  /// kick of each block in the same pass. Returns true if a velocity became non-finite.
  bool sum_contact_forces(bool then_kick);
  void add_air_drag(std::size_t begin, std::size_t end);  ///< WorldConfig::air_drag into the contact sums
  Status check_finite();
  /// Runs f(block, begin, end) over fixed blocks of [0, n): inline with one thread, else in the
  /// world's arena. Blocks are data ranges, never thread shares.
  template <class F>
  void for_blocks(std::size_t n, std::size_t block, F&& f) {
    const std::size_t nblocks = (n + block - 1) / block;
    auto run = [&](std::size_t b) { f(b, b * block, std::min(n, (b + 1) * block)); };
    if (!arena || nblocks <= 1) {
      for (std::size_t b = 0; b < nblocks; ++b) run(b);
      return;
    }
    arena->execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nblocks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t b = r.begin(); b != r.end(); ++b) run(b);
      });
    });
  }

  /// c = c[order] for every column that for_each(f) visits, the columns in parallel (each a pure
  /// gather: the same bits for any thread count). Each thread keeps one scratch column per type.
  template <class ForEachColumn>
  void permute_columns(ForEachColumn&& for_each, const std::vector<std::uint32_t>& order) {
    std::vector<std::function<void()>> gathers;
    for_each([&](auto& column) {
      gathers.emplace_back([&column, &order] {
        using Column = std::remove_reference_t<decltype(column)>;
        static thread_local Column scratch;
        scratch.resize(order.size());
        for (std::size_t i = 0; i < order.size(); ++i) scratch[i] = column[order[i]];
        column.swap(scratch);
      });
    });
    for_blocks(gathers.size(), 1, [&](std::size_t k, std::size_t, std::size_t) { gathers[k](); });
  }
  /// for_blocks as a detail::BlockRunner, for the neighbour search's passes
  detail::BlockRunner block_runner() {
    return [this](std::size_t n, std::size_t block, const detail::BlockFn& f) { for_blocks(n, block, f); };
  }

  // ---- the quarter wedge (WorldConfig::quarter_wedge, world_wedge.cpp): images at the store's
  //      tail [real_count(), store.size()), made at each rebuild, copied from their particles after
  //      each drift ----
  static constexpr std::uint32_t kImageShift = 30;  ///< an image's id: its particle's id | k << 30
  static constexpr std::uint32_t kSourceIdMask = (std::uint32_t{1} << kImageShift) - 1;
  std::size_t image_count = 0;
  [[nodiscard]] std::size_t real_count() const { return store.size() - image_count; }
  std::vector<std::uint32_t> image_source;  ///< per image: its particle's memory index
  std::vector<std::uint8_t> image_turns;    ///< per image: k, the quarter turns (1..3)
  std::vector<std::int64_t> image_of;       ///< per particle, 3 entries (k = 1..3): the image's index or -1
  std::vector<std::uint8_t> scratch_turns;  ///< the fold's quarter turns per particle
  std::uint64_t wedge_crossings = 0;        ///< particles turned back into the wedge so far
  std::size_t wedge_turned_rows = 0;        ///< live contacts turned with them so far
  std::uint64_t wedge_axis_skipped = 0, wedge_axis_warned = 0;
  /// The memory index of a pair row's partner id (a particle's or an image's), -1 if none.
  [[nodiscard]] std::int64_t index_of_partner(std::uint32_t id) const;
  void drop_images();      ///< the store back to its particles (before edits and the re-sort)
  void fold_into_wedge();  ///< particles outside turned back, their contacts re-keyed and turned
  /// The largest squared distance of a particle outside the wedge [m^2] (0 when all are inside).
  [[nodiscard]] double wedge_outside2();
  /// How far a particle may be outside the wedge before a fold [m]: the skin. Between folds the
  /// images reach this much further.
  [[nodiscard]] double wedge_fold_margin() const {
    return config.quarter_wedge_margin >= 0.0 ? config.quarter_wedge_margin : skin > 0.0 ? skin : 0.0;
  }
  void make_images(double reach);  ///< after the re-sort: every particle within `reach` of the wedge once turned
  void refresh_images();           ///< images copied again from their particles (after each drift)
  void image_pairs(double extra, CellBlockPairs& out);       ///< candidate pairs (particle, image)
  void add_image_sums(std::size_t first, std::size_t last);  ///< images' sums turned back into their particles'
  void report_wedge_axis();
  // ---- world_contacts.cpp ----
  void rebuild();  ///< re-sort, remove lost, candidates, re-link live contacts
  /// Removes particles whose centre left the domain (recorded in `lost`) and those marked by
  /// remove_particles (counted); the columns keep their order. Returns the largest radius left.
  double remove_leaving_particles();
  /// LiveContacts::sort_by_particles' order, its columns gathered in parallel
  void sort_rows_by_particles(detail::LiveContacts& rows) {
    permute_columns([&](auto f) { rows.for_each_column(f); }, rows.particle_order(row_groups()));
  }
  void update_walls_now();
  void update_rows();  ///< ends and begins from the filters' lists
  /// Removes the rows flagged in scratch_flags, with their end events; moved rows are re-linked.
  void end_rows(detail::LiveContacts& rows, detail::CandidateSlots& slots, bool wall);
  void finish_events();  ///< ids for new contacts, sorted event list
  ContactView view_of(const detail::LiveContacts& c, std::size_t r, bool wall) const;
  /// A row's largest overlap so far: delta_max, or, for a law whose delta_max moves back
  /// (hooke_hysteresis), the peak the row keeps apart.
  double peak_overlap(const detail::LiveContacts& c, std::size_t r) const {
    return pair_laws[c.law[r]].model == ContactModel::hooke_hysteresis ? c.overlap_peak[r] : c.overlap_max[r];
  }

  // ---- world_feature_walls.cpp ----
  void rebuild_feature_candidates(double margin);  ///< and re-link plate rows (after a re-sort)
  void feature_filter();                           ///< geometry of touching studs, begins and ends
  void update_feature_rows();
  /// Records an ended contact: its event and its overlap class.
  void record_end(const detail::LiveContacts& rows, std::size_t r, bool wall);

  // ---- initial_check.cpp ----
  /// New spheres against the walls and each other, over the fresh candidate lists (so never
  /// O(N^2)): an error naming them, or with config.allow_initial_overlaps one warning. Clears
  /// unchecked_particles unless it fails.
  Status check_new_particles();

  // ---- tables and checks ----
  Status rebuild_law_table();
  double quarter_period_min() const;  ///< stiffest quarter-period over pairs and smallest particle
  /// The time step: the resolved one, else config.time_step, else the automatic one (0 without
  /// particles or materials).
  double time_step_now() const;
  Status check_time_step();
};

}  // namespace dem
