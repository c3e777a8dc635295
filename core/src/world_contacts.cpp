// Neighbour upkeep (re-sort by cell, removal of lost particles, candidate slots), live contact
// rows (begin, end, re-linking across rebuilds by stable-id keys), contact events and views.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "world_impl.hpp"

namespace dem {

namespace {
constexpr std::uint64_t pair_key(std::uint32_t lo, std::uint32_t hi) { return (std::uint64_t{lo} << 32) | hi; }
constexpr std::uint64_t wall_key(std::uint32_t id, std::uint32_t wall, std::uint32_t feature) {
  return (std::uint64_t{id} << 32) | (std::uint64_t{wall} << 24) | feature;
}

bool inside(const WorldConfig& c, double x, double y, double z) {
  return x >= c.domain_min.x && x <= c.domain_max.x && y >= c.domain_min.y && y <= c.domain_max.y &&
         z >= c.domain_min.z && z <= c.domain_max.z;
}
}  // namespace

void World::Impl::update_walls_now() {
  const double t = static_cast<double>(step) * dt;
  walls_now.resize(walls.size());
  for (std::size_t i = 0; i < walls.size(); ++i) {
    kernels::WallGeometry g = walls[i].at_rest;
    for (int d = 0; d < 3; ++d) g.point[d] = walls[i].at_rest.point[d] + g.velocity[d] * t;
    walls_now[i] = g;
  }
}

ContactView World::Impl::view_of(const detail::LiveContacts& c, std::size_t r, bool wall) const {
  ContactView v;
  v.contact_id = c.contact_id[r];
  const std::uint64_t k = c.key[r];
  v.a = ParticleId{static_cast<std::uint32_t>(k >> 32)};
  // materials: a particle's own (a removed or lost one's from the row's law, material_a * n + b)
  const auto nmat = static_cast<std::uint32_t>(std::max<std::size_t>(1, materials.size()));
  auto material_of = [&](ParticleId id, std::uint32_t from_law) {
    const std::int64_t i = id.value < index_of_id.size() ? index_of_id[id.value] : -1;
    return MaterialId{i >= 0 ? store.material[static_cast<std::size_t>(i)] : from_law};
  };
  v.material_a = material_of(v.a, c.law[r] / nmat);
  if (wall) {
    v.kind = ContactKind::particle_wall;
    v.wall = WallId{static_cast<std::uint32_t>((k >> 24) & 0xffu)};
    v.feature = static_cast<std::uint32_t>(k & 0xffffffu);
    v.material_b = v.wall.value < walls.size() ? walls[v.wall.value].material : MaterialId{c.law[r] % nmat};
  } else {
    // a quarter wedge's image partner is named by its particle (the row's vectors are a's side)
    v.b = ParticleId{static_cast<std::uint32_t>(k & (config.quarter_wedge ? kSourceIdMask : 0xffffffffu))};
    v.material_b = material_of(v.b, c.law[r] % nmat);
  }
  v.overlap = c.overlap[r];
  v.overlap_max = peak_overlap(c, r);
  v.normal = {c.nx[r], c.ny[r], c.nz[r]};
  v.normal_force = c.normal_force[r];
  v.cohesion_force = c.cohesion_force[r];
  v.tangential_force = {c.fa_x[r] + c.normal_force[r] * c.nx[r], c.fa_y[r] + c.normal_force[r] * c.ny[r],
                        c.fa_z[r] + c.normal_force[r] * c.nz[r]};
  v.relative_velocity = {c.vr_x[r], c.vr_y[r], c.vr_z[r]};
  v.rolling_torque = {c.rolling_torque_x[r], c.rolling_torque_y[r], c.rolling_torque_z[r]};
  v.start_step = c.start_step[r];
  v.max_normal_force = c.max_normal_force[r];
  v.peak_position = {c.peak_x[r], c.peak_y[r], c.peak_z[r]};
  v.impact_speed = c.impact_speed[r];
  v.dissipated_work = c.work[r];
  v.force_time = c.force_time[r];
  v.impulse = c.impulse[r];
  return v;
}

void World::Impl::end_rows(detail::LiveContacts& rows, detail::CandidateSlots& slots, bool wall) {
  std::vector<std::uint8_t>& flagged = scratch_flags;
  std::vector<std::uint32_t>& gone = scratch_rows;
  gone.clear();
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (flagged[r]) {
      record_end(rows, r, wall);
      if (lists.valid) lists_drop_row(rows, r);
      if (rows.slot[r] < slots.size() && slots.row[rows.slot[r]] == static_cast<std::int32_t>(r))
        slots.row[rows.slot[r]] = -1;
      gone.push_back(static_cast<std::uint32_t>(r));
    }
  rows.remove_rows(gone, [&](std::size_t from, std::size_t to) {
    slots.row[rows.slot[to]] = static_cast<std::int32_t>(to);
    if (lists.valid) lists_move_row(rows, from, to);
  });
}

void World::Impl::update_rows() {
  auto apply = [&](detail::LiveContacts& rows, detail::CandidateSlots& slots, std::vector<BlockLists>& blocks,
                   bool wall) {
    bool any_ended = false;
    for (BlockLists& b : blocks) any_ended = any_ended || b.n_ended > 0;
    if (any_ended) {
      scratch_flags.assign(rows.size(), 0);
      for (BlockLists& b : blocks)
        for (std::size_t k = 0; k < b.n_ended; ++k) scratch_flags[b.ended[k]] = 1;
      end_rows(rows, slots, wall);
    }
    const std::size_t before = rows.size();
    for (BlockLists& b : blocks)  // in block order: the row order is fixed by data, not by threads
      for (std::size_t k = 0; k < b.n_began; ++k) {
        const std::uint32_t s = b.began[k];
        slots.row[s] = static_cast<std::int32_t>(rows.size());
        rows.begin(slots, s, step);
        if (lists.valid) lists_add_row(rows, rows.size() - 1);
      }
    return before;
  };
  pair_rows_before = apply(pair_rows, pair_slots, pair_blocks, false);
  wall_rows_before = apply(wall_rows, wall_slots, wall_blocks, true);
}

double World::Impl::remove_leaving_particles() {
  drop_images();  // the next rebuild makes them again
  detail::ParticleStore& p = store;
  auto requested = [&](std::size_t i) {
    return removal_pending && p.id[i] < removal_requested.size() && removal_requested[p.id[i]] != 0;
  };
  // each block finds whether it has one and its largest radius (max: any order gives the same)
  const std::size_t nb = (p.size() + kParticleBlock - 1) / kParticleBlock;
  std::vector<char> block_lost(nb, 0);
  std::vector<double> block_r_max(nb, 0.0);
  for_blocks(p.size(), kParticleBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
    char out = 0;
    double r = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      out |= inside(config, p.pos_x[i], p.pos_y[i], p.pos_z[i]) && !requested(i) ? 0 : 1;
      r = std::max(r, p.radius[i]);
    }
    block_lost[blk] = out;
    block_r_max[blk] = r;
  });
  double r_max = 0.0;
  for (double r : block_r_max) r_max = std::max(r_max, r);
  if (std::find(block_lost.begin(), block_lost.end(), 1) != block_lost.end()) {
    std::vector<std::uint32_t> keep;
    keep.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (requested(i)) {  // the host's removal (also when the centre has left the domain too)
        ++removed_count;
      } else if (inside(config, p.pos_x[i], p.pos_y[i], p.pos_z[i])) {
        keep.push_back(static_cast<std::uint32_t>(i));
        continue;
      } else {
        lost.push_back(
            {ParticleId{p.id[i]}, step, {p.pos_x[i], p.pos_y[i], p.pos_z[i]}, {p.vel_x[i], p.vel_y[i], p.vel_z[i]}});
      }
      index_of_id[p.id[i]] = -1;
      drop_loads(p.id[i]);
    }
    permute_columns([&](auto f) { p.for_each_column(f); }, keep);
    for (std::size_t i = 0; i < p.size(); ++i) index_of_id[p.id[i]] = static_cast<std::int64_t>(i);
    r_max = 0.0;
    for (double r : p.radius) r_max = std::max(r_max, r);
    std::erase_if(unchecked_particles, [&](std::uint32_t id) { return index_of_id[id] < 0; });
    ++contacts_version;
    lists.valid = false;  // memory indices moved
  }
  removal_pending = false;
  return r_max;
}

void World::Impl::pair_filter_ranges(double closable, std::vector<std::pair<std::size_t, std::size_t>>& out) const {
  out.clear();
  // the first bin whose every gap exceeds closable: bin q >= 1 holds gaps >= (q - 1) band (the
  // bin was found by floor(gap / band): a relative margin covers that division's rounding)
  std::size_t read = kGapBins;
  if (pair_gap_bins.band > 0.0)
    for (std::size_t q = 1; q < kGapBins; ++q)
      if (static_cast<double>(q - 1) * pair_gap_bins.band * (1.0 - 1e-9) > closable) {
        read = q;
        break;
      }
  const std::size_t ncb = pair_gap_bins.start.size() / (kGapBins + 1);
  for (std::size_t blk = 0; blk < ncb; ++blk) {
    const std::size_t* at = pair_gap_bins.start.data() + blk * (kGapBins + 1);
    if (at[read] > at[0]) out.emplace_back(at[0], at[read]);
  }
}

void World::Impl::rebuild() {
  // the reference positions are the current ones again (below): nothing has closed but the margin,
  // far above the rounding of a gap (~1e-18 m), so that a pair the filter's own arithmetic finds
  // touching is never passed over by the gap's
  closable_since_rebuild = kGapMargin;
  lists.valid = lists.overflowed = false;  // particles and rows are re-sorted: the sums make them again
  const auto t_start = std::chrono::steady_clock::now();
  detail::ParticleStore& p = store;
  const detail::BlockRunner run = block_runner();
  // 0. the quarter wedge: images go; particles that left the wedge come back turned, with their contacts
  //    (only when one is further out than the fold margin: then the folds' steps are fixed by the
  //    motion alone, not by when lists are rebuilt, and a continuation from a state keeps every bit)
  if (config.quarter_wedge) {
    drop_images();
    if (wedge_outside2() > wedge_fold_margin() * wedge_fold_margin()) fold_into_wedge();
  }
  // 1. particles whose centre left the domain are removed and recorded, never dropped silently,
  //    with those the host removed
  const double r_max = remove_leaving_particles();

  // 2. re-sort by (cell, id) for locality: keys and the radix passes by blocks, every column
  //    gathered in parallel, the occupied cells from the sorted keys
  const double lo[3] = {config.domain_min.x, config.domain_min.y, config.domain_min.z};
  const double hi[3] = {config.domain_max.x, config.domain_max.y, config.domain_max.z};
  const double extra = std::max(config.interaction_range, bridge_range) + skin;
  detail::configure_grid(grid, lo, hi, std::max(2.0 * r_max + extra, 1e-9));
  detail::cell_keys(grid, p, scratch_keys, run);
  const std::vector<std::uint32_t> order = detail::sorted_order(scratch_keys, index_of_id, run);
  permute_columns([&](auto f) { p.for_each_column(f); }, order);
  permute_columns([&](auto f) { f(scratch_keys); }, order);
  for_blocks(p.size(), kParticleBlock, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) index_of_id[p.id[i]] = static_cast<std::int64_t>(i);  // ids differ
  });
  detail::index_cells(grid, scratch_keys);
  // the wedge's images, at the store's tail (not in the cells: they look for partners themselves)
  if (config.quarter_wedge) make_images(2.0 * r_max + extra + wedge_fold_margin());

  // 3. candidate slots: pairs from the cell sweep, walls particle-major
  // blocks of cells in parallel, concatenated in block order (the same list for any thread count)
  constexpr std::size_t kCellBlock = 512;
  const std::size_t ncell = grid.cell_key.size(), ncell_blocks = (ncell + kCellBlock - 1) / kCellBlock;
  // the wedge's pairs of a particle and an image: one block more, after the cells'
  const std::size_t ncb = ncell_blocks + (config.quarter_wedge ? 1 : 0);
  if (cell_block_pairs.size() < ncb) cell_block_pairs.resize(ncb);
  if (config.quarter_wedge) image_pairs(extra, cell_block_pairs[ncell_blocks]);
  for_blocks(ncell, kCellBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    CellBlockPairs& out = cell_block_pairs[blk];
    detail::candidate_pairs(grid, p, extra, begin, end, kernels->pair_candidates, out.a, out.b, out.gap);
  });
  // the blocks' pairs go to the slots at their block's offset, in parallel (the order is the blocks')
  std::vector<std::size_t> block_at(ncb + 1, 0);
  for (std::size_t blk = 0; blk < ncb; ++blk) block_at[blk + 1] = block_at[blk] + cell_block_pairs[blk].a.size();
  const auto nmat = static_cast<std::uint32_t>(materials.size());
  pair_slots.resize(block_at[ncb]);
  // Within its block, each pair goes to one of kGapBins by its gap (touching first, then bands of
  // the candidate reach), in a stable counting sort, and pair_gap_bins keeps where each bin starts:
  // the filter reads only the bins whose gaps two particles can have closed since the rebuild.
  const double band = extra / static_cast<double>(kGapBins - 1);
  pair_gap_bins.band = band > 0.0 ? band : 0.0;
  pair_gap_bins.start.assign(ncb * (kGapBins + 1), 0);
  for_blocks(ncb, 1, [&](std::size_t blk, std::size_t, std::size_t) {
    const std::vector<std::uint32_t>& ba = cell_block_pairs[blk].a;
    const std::vector<std::uint32_t>& bb = cell_block_pairs[blk].b;
    const std::vector<double>& gap = cell_block_pairs[blk].gap;  // from the sweep: no second gather
    static thread_local std::vector<std::uint8_t> bin;
    bin.resize(ba.size());
    std::size_t at[kGapBins + 1] = {};
    for (std::size_t k = 0; k < ba.size(); ++k) {
      const double b = gap[k] <= 0.0 || !(band > 0.0) ? 0.0 : 1.0 + std::floor(gap[k] / band);
      bin[k] = static_cast<std::uint8_t>(std::min<double>(b, kGapBins - 1));
      ++at[bin[k] + 1];
    }
    for (std::size_t q = 0; q < kGapBins; ++q) at[q + 1] += at[q];
    for (std::size_t q = 0; q <= kGapBins; ++q) pair_gap_bins.start[blk * (kGapBins + 1) + q] = block_at[blk] + at[q];
    for (std::size_t k = 0; k < ba.size(); ++k) {
      const std::size_t s = block_at[blk] + at[bin[k]]++;
      pair_slots.a[s] = ba[k];
      pair_slots.b[s] = bb[k];
      pair_slots.law[s] = p.material[ba[k]] * nmat + p.material[bb[k]];
      pair_slots.key[s] = pair_key(p.id[ba[k]], p.id[bb[k]]);
      pair_slots.gap[s] = gap[k];
    }
  });
  const std::uint32_t* ca = pair_slots.a.data();
  const std::size_t n_pair_slots = pair_slots.size();
  const std::size_t n = real_count();  // images touch no wall: their particles do
  // wall slots are wall-major, particles ascending within a wall
  const kernels::ParticleColumns columns = p.columns();
  std::vector<std::uint32_t> wa(n * walls_now.size()), wb;
  wall_slot_start.assign(walls_now.size() + 1, 0);
  std::size_t nws = 0;
  constexpr std::size_t kWallBlock = 4096;
  const std::size_t nwb = (n + kWallBlock - 1) / kWallBlock;
  std::vector<std::size_t> found(nwb);
  for (std::size_t wi = 0; wi < walls_now.size(); ++wi) {
    if (walls_now[wi].kind < kernels::kWallFeatures) {  // plates have their own candidates
      // blocks of particles in parallel, each into its own stretch, then packed in block order
      std::uint32_t* out = wa.data() + nws;
      for_blocks(n, kWallBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
        found[blk] = kernels->wall_candidates({columns, &walls_now[wi], extra, first, last, out + first});
      });
      std::size_t at = 0;
      for (std::size_t blk = 0; blk < nwb; ++blk) {
        if (at != blk * kWallBlock) std::copy(out + blk * kWallBlock, out + blk * kWallBlock + found[blk], out + at);
        at += found[blk];
      }
      nws += at;
    }
    wall_slot_start[wi + 1] = static_cast<std::uint32_t>(nws);
  }
  wa.resize(nws);
  wall_slots.resize(nws);
  for (std::size_t wi = 0; wi < walls_now.size(); ++wi) {
    const std::size_t first_slot = wall_slot_start[wi];
    for_blocks(wall_slot_start[wi + 1] - first_slot, kWallBlock, [&](std::size_t, std::size_t first, std::size_t last) {
      for (std::size_t s = first_slot + first; s < first_slot + last; ++s) {
        wall_slots.a[s] = wa[s];
        wall_slots.b[s] = static_cast<std::uint32_t>(wi);
        wall_slots.law[s] = p.material[wa[s]] * nmat + walls[wi].material.value;
        wall_slots.key[s] = wall_key(p.id[wa[s]], static_cast<std::uint32_t>(wi), 0);
      }
    });
  }

  // 4. the live rows by their first particle's new index (a CSR over particles, a few rows each)
  const std::size_t nrows = pair_rows.size();
  relink_b.resize(nrows);
  relink_start.assign(n + 1, 0);
  for (std::size_t r = 0; r < nrows; ++r) {
    const std::uint64_t k = pair_rows.key[r];
    const auto partner = static_cast<std::uint32_t>(k & 0xffffffffu);
    const std::int64_t ia = index_of_id[k >> 32],
                       ib = config.quarter_wedge ? index_of_partner(partner) : index_of_id[partner];
    pair_rows.slot[r] = ~std::uint32_t{0};
    relink_b[r] = ia >= 0 && ib >= 0 ? static_cast<std::uint32_t>(ib) : ~std::uint32_t{0};
    if (ia >= 0 && ib >= 0) ++relink_start[static_cast<std::size_t>(ia) + 1];
    pair_rows.a[r] = ia >= 0 ? static_cast<std::uint32_t>(ia) : 0;
  }
  for (std::size_t i = 0; i < n; ++i) relink_start[i + 1] += relink_start[i];
  relink_row.resize(relink_start[n]);
  {
    std::vector<std::uint32_t> fill(relink_start.begin(), relink_start.end() - 1);
    for (std::size_t r = 0; r < nrows; ++r)
      if (relink_b[r] != ~std::uint32_t{0}) relink_row[fill[pair_rows.a[r]]++] = static_cast<std::uint32_t>(r);
  }
  // 5. each new slot takes the live row of its pair, if there is one (slots by blocks in parallel:
  //    a pair has one slot, so each row is written by one slot at most); a row left without a slot
  //    has separated
  for_blocks(n_pair_slots, kSlotBlock, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t s = first; s < last; ++s) {
      const std::uint32_t ia = ca[s];
      for (std::uint32_t e = relink_start[ia]; e < relink_start[ia + 1]; ++e) {
        const std::uint32_t r = relink_row[e];
        if (relink_b[r] == pair_slots.b[s]) {
          pair_rows.b[r] = relink_b[r];
          pair_rows.slot[r] = static_cast<std::uint32_t>(s);
        }
      }
    }
  });
  scratch_flags.resize(nrows);
  for (std::size_t r = 0; r < nrows; ++r) scratch_flags[r] = pair_rows.slot[r] == ~std::uint32_t{0} ? 1 : 0;
  end_rows(pair_rows, pair_slots, false);
  sort_rows_by_particles(pair_rows);
  for (std::size_t r = 0; r < pair_rows.size(); ++r) pair_slots.row[pair_rows.slot[r]] = static_cast<std::int32_t>(r);
  scratch_flags.assign(wall_rows.size(), 0);
  for_blocks(wall_rows.size(), kRowRelinkBlock, [&](std::size_t, std::size_t first_row, std::size_t last_row) {
    for (std::size_t r = first_row; r < last_row; ++r) {  // rows apart: each writes its own
      const std::uint64_t k = wall_rows.key[r];
      const std::int64_t ia = index_of_id[k >> 32];
      bool found = false;
      const auto wi = static_cast<std::uint32_t>((k >> 24) & 0xffu);
      if (ia >= 0 && wi < walls_now.size()) {  // binary search in the wall's range, by particle index
        const auto first = wall_slots.a.begin() + wall_slot_start[wi],
                   last = wall_slots.a.begin() + wall_slot_start[wi + 1];
        for (auto it = std::lower_bound(first, last, static_cast<std::uint32_t>(ia));
             it != last && *it == static_cast<std::uint32_t>(ia) && !found; ++it) {
          const auto slot = static_cast<std::uint32_t>(it - wall_slots.a.begin());
          if (wall_slots.key[slot] == k) {
            wall_rows.a[r] = static_cast<std::uint32_t>(ia);
            wall_rows.slot[r] = slot;
            found = true;
          }
        }
      }
      scratch_flags[r] = found ? 0 : 1;
      if (!found) wall_rows.slot[r] = ~std::uint32_t{0};
    }
  });
  end_rows(wall_rows, wall_slots, true);
  sort_rows_by_particles(wall_rows);
  for (std::size_t r = 0; r < wall_rows.size(); ++r) wall_slots.row[wall_rows.slot[r]] = static_cast<std::int32_t>(r);

  rebuild_feature_candidates(extra);
  if (config.quarter_wedge) report_wedge_axis();

  choose_skin_frame_omega();
  p.ref_x.resize(p.size());
  p.ref_y.resize(p.size());
  p.ref_z.resize(p.size());
  for_blocks(p.size(), kParticleBlock, [&](std::size_t, std::size_t first, std::size_t last) {
    std::copy(p.pos_x.begin() + first, p.pos_x.begin() + last, p.ref_x.begin() + first);
    std::copy(p.pos_y.begin() + first, p.pos_y.begin() + last, p.ref_y.begin() + first);
    std::copy(p.pos_z.begin() + first, p.pos_z.begin() + last, p.ref_z.begin() + first);
  });
  rebuild_step = step;
  rebuild_needed = false;
  ++contacts_version;
  ++phase.rebuilds;
  phase.rebuild += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
}

void World::Impl::choose_skin_frame_omega() {
  skin_frame_omega = 0.0;
  if (!skin_frame_on) return;
  // The turn rate that minimises the largest speed seen from the turning frame, max_i |v_i - W n x
  // (x_i - o)|, over every 8th particle in memory order (a data-fixed sample): each term is convex
  // in W, so their max is, and a golden-section search within the sample's own rates finds it.
  // Any rate is a valid frame (the criterion stays exact); a good one makes rebuilds rarer.
  const detail::ParticleStore& p = store;
  const std::size_t n_real = real_count();  // images move as their particles
  const double* n = skin_frame_n;
  const double o[3] = {config.skin_frame_point.x, config.skin_frame_point.y, config.skin_frame_point.z};
  struct Sample {
    double rho, v_turn, v_rest2;  // distance from the axis, speed round it, the rest of v squared
  };
  // the sample by particle blocks in parallel (block starts are multiples of 8), joined in block order
  const std::size_t nb = (n_real + kParticleBlock - 1) / kParticleBlock;
  std::vector<std::vector<Sample>> per_block(nb);
  std::vector<double> block_lo(nb, INFINITY), block_hi(nb, -INFINITY);
  for_blocks(n_real, kParticleBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; i += 8) {
      const double r[3] = {p.pos_x[i] - o[0], p.pos_y[i] - o[1], p.pos_z[i] - o[2]};
      const double along = r[0] * n[0] + r[1] * n[1] + r[2] * n[2];
      const double q[3] = {r[0] - along * n[0], r[1] - along * n[1], r[2] - along * n[2]};  // radial
      const double rho = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
      const double v[3] = {p.vel_x[i], p.vel_y[i], p.vel_z[i]};
      const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      if (!(rho > 1e-9) || !std::isfinite(v2)) continue;
      // tangential direction t = n x q / rho
      const double t[3] = {(n[1] * q[2] - n[2] * q[1]) / rho, (n[2] * q[0] - n[0] * q[2]) / rho,
                           (n[0] * q[1] - n[1] * q[0]) / rho};
      const double vt = v[0] * t[0] + v[1] * t[1] + v[2] * t[2];
      per_block[blk].push_back({rho, vt, std::max(0.0, v2 - vt * vt)});
      block_lo[blk] = std::min(block_lo[blk], vt / rho);
      block_hi[blk] = std::max(block_hi[blk], vt / rho);
    }
  });
  std::vector<Sample> sample;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t blk = 0; blk < nb; ++blk) {
    sample.insert(sample.end(), per_block[blk].begin(), per_block[blk].end());
    lo = std::min(lo, block_lo[blk]);
    hi = std::max(hi, block_hi[blk]);
  }
  if (sample.empty() || !(hi >= lo)) return;
  constexpr std::size_t kSampleBlock = 16384;  // a large sample's maximum by blocks (max: any order)
  std::vector<double> block_worst((sample.size() + kSampleBlock - 1) / kSampleBlock);
  auto worst = [&](double w) {
    auto range_worst = [&](std::size_t first, std::size_t last) {
      double m = 0.0;
      for (std::size_t k = first; k < last; ++k) {
        const double d = sample[k].v_turn - w * sample[k].rho;
        m = std::max(m, sample[k].v_rest2 + d * d);
      }
      return m;
    };
    if (block_worst.size() <= 1) return range_worst(0, sample.size());
    for_blocks(sample.size(), kSampleBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
      block_worst[blk] = range_worst(first, last);
    });
    return *std::max_element(block_worst.begin(), block_worst.end());
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = worst(x1), f2 = worst(x2);
  for (int k = 0; k < 40 && hi - lo > 1e-6 * (1.0 + std::abs(hi)); ++k) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - g * (hi - lo), f1 = worst(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + g * (hi - lo), f2 = worst(x2);
    }
  }
  const double best = 0.5 * (lo + hi);
  skin_frame_omega = worst(best) < worst(0.0) ? best : 0.0;  // never worse than not turning
}

void World::Impl::finish_events() {
  auto begun = [&](detail::LiveContacts& rows, std::size_t before, bool wall) {
    std::vector<std::uint32_t> fresh;
    for (std::size_t r = before; r < rows.size(); ++r) fresh.push_back(static_cast<std::uint32_t>(r));
    std::sort(fresh.begin(), fresh.end(), [&](std::uint32_t l, std::uint32_t r) { return rows.key[l] < rows.key[r]; });
    for (std::uint32_t r : fresh) {
      rows.contact_id[r] = next_contact_id++;
      events.push_back({ContactEvent::Type::begin, view_of(rows, r, wall), step});
    }
  };
  begun(pair_rows, pair_rows_before, false);
  begun(wall_rows, wall_rows_before, true);
  begun(feature_rows, feature_rows_before, true);
  pair_rows_before = pair_rows.size();
  wall_rows_before = wall_rows.size();
  feature_rows_before = feature_rows.size();
  std::sort(events.begin(), events.end(), [](const ContactEvent& l, const ContactEvent& r) {
    if (l.contact.kind != r.contact.kind) return l.contact.kind < r.contact.kind;
    if (l.contact.a != r.contact.a) return l.contact.a < r.contact.a;
    if (l.contact.kind == ContactKind::particle_particle)  // a quarter wedge's b and its image: by id
      return l.contact.b != r.contact.b ? l.contact.b < r.contact.b : l.contact.contact_id < r.contact.contact_id;
    if (l.contact.wall.value != r.contact.wall.value) return l.contact.wall.value < r.contact.wall.value;
    return l.contact.feature < r.contact.feature;
  });
}

}  // namespace dem
