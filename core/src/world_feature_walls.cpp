// Feature walls in the world (hatched plates, meshes): candidates (particles near such a wall),
// the per-step geometry pass that finds every touching feature in the wall's frame (and, for a
// liquid bridge's law, a live contact's feature until the gap passes the rupture distance), and
// the rows of those contacts.
#include <algorithm>
#include <cmath>

#include "world_impl.hpp"

namespace dem {

namespace {
constexpr std::size_t kPlateBlock = 512;
constexpr int kMaxTouches = 16;  // a sphere over a crossing touches 4 studs and the floor

/// The geometry the plate pass hands to the law: overlap, normal and surface velocity.
void store_touch(detail::LiveContacts& rows, std::size_t r, const detail::FeatureTouch& t) {
  rows.overlap[r] = t.overlap;
  rows.nx[r] = t.normal[0];
  rows.ny[r] = t.normal[1];
  rows.nz[r] = t.normal[2];
  rows.uw_x[r] = t.velocity[0];
  rows.uw_y[r] = t.velocity[1];
  rows.uw_z[r] = t.velocity[2];
}

struct RowsFrozenSide final : detail::FrozenSide {
  const detail::LiveContacts* rows;
  const std::uint32_t* list;
  std::uint32_t begin, end;
  bool of(std::uint32_t feature, double out[3]) const override {
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t r = list[k];
      if ((rows->key[r] & 0xffffffu) == feature) {
        out[0] = rows->frozen_x[r];
        out[1] = rows->frozen_y[r];
        out[2] = rows->frozen_z[r];
        return true;
      }
    }
    return false;
  }
};
}  // namespace

void World::Impl::rebuild_feature_candidates(double margin) {
  const detail::ParticleStore& p = store;
  feature_candidates.clear();
  if (feature_walls.empty()) return;
  // particle blocks in parallel, each its own list, joined in block order: particle-major, ascending
  const std::size_t n = real_count();  // a quarter wedge's images touch no wall: their particles do
  const std::size_t nb = (n + kParticleBlock - 1) / kParticleBlock;
  std::vector<std::vector<FeatureCandidate>> found_in(nb);
  for_blocks(n, kParticleBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      const double x[3] = {p.pos_x[i], p.pos_y[i], p.pos_z[i]};
      for (std::size_t w = 0; w < walls.size(); ++w)
        if (feature_wall_of[w] >= 0 &&
            feature_walls[static_cast<std::size_t>(feature_wall_of[w])]->near(x, p.radius[i], margin))
          found_in[blk].push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w)});
    }
  });
  for (const auto& f : found_in) feature_candidates.insert(feature_candidates.end(), f.begin(), f.end());
  // re-link live rows: new particle index and candidate; a row without a candidate has separated
  scratch_flags.assign(feature_rows.size(), 0);
  for_blocks(feature_rows.size(), kRowRelinkBlock, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t r = first; r < last; ++r) {  // rows apart: each writes its own
      const std::uint64_t k = feature_rows.key[r];
      const std::int64_t ia = index_of_id[k >> 32];
      const auto wall = static_cast<std::uint32_t>((k >> 24) & 0xffu);
      const auto it = std::lower_bound(feature_candidates.begin(), feature_candidates.end(), FeatureCandidate{0, 0},
                                       [&](const FeatureCandidate& c, const FeatureCandidate&) {
                                         return c.particle < static_cast<std::uint64_t>(ia) ||
                                                (c.particle == static_cast<std::uint64_t>(ia) && c.wall < wall);
                                       });
      const bool found = ia >= 0 && it != feature_candidates.end() && it->particle == static_cast<std::uint32_t>(ia) &&
                         it->wall == wall;
      if (found) {
        feature_rows.a[r] = static_cast<std::uint32_t>(ia);
        feature_rows.slot[r] = static_cast<std::uint32_t>(it - feature_candidates.begin());
      } else {
        scratch_flags[r] = 1;
      }
    }
  });
  const bool any = std::find(scratch_flags.begin(), scratch_flags.end(), 1) != scratch_flags.end();
  if (any) {
    scratch_rows.clear();
    for (std::size_t r = 0; r < feature_rows.size(); ++r)
      if (scratch_flags[r]) {
        record_end(feature_rows, r, true);
        scratch_rows.push_back(static_cast<std::uint32_t>(r));
      }
    feature_rows.remove_rows(scratch_rows, [](std::size_t, std::size_t) {});
  }
  if (row_groups() != nullptr) feature_rows.sort_by_particles(row_groups());  // a run per model
}

void World::Impl::feature_filter() {
  const std::size_t nc = feature_candidates.size();
  // this step's rows per candidate (counting sort)
  feature_row_start.assign(nc + 1, 0);
  for (std::size_t r = 0; r < feature_rows.size(); ++r) ++feature_row_start[feature_rows.slot[r] + 1];
  for (std::size_t c = 0; c < nc; ++c) feature_row_start[c + 1] += feature_row_start[c];
  feature_row_list.resize(feature_rows.size());
  {
    std::vector<std::uint32_t> fill(feature_row_start.begin(), feature_row_start.end() - 1);
    for (std::size_t r = 0; r < feature_rows.size(); ++r)
      feature_row_list[fill[feature_rows.slot[r]]++] = static_cast<std::uint32_t>(r);
  }
  const std::size_t nblocks = (nc + kPlateBlock - 1) / kPlateBlock;
  if (feature_blocks.size() < nblocks) feature_blocks.resize(nblocks);
  for (auto& b : feature_blocks) {
    b.began.clear();
    b.ended.clear();
    b.tunnelled = 0;
  }
  const double t = static_cast<double>(step) * dt;
  std::vector<detail::WallFrame> frames(feature_walls.size());
  for (std::size_t k = 0; k < feature_walls.size(); ++k) frames[k] = feature_walls[k]->frame(t);
  detail::LiveContacts& rows = feature_rows;
  const detail::ParticleStore& p = store;
  const auto nmat = static_cast<std::uint32_t>(materials.size());
  for_blocks(nc, kPlateBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    FeatureBlock& out = feature_blocks[blk];
    detail::FeatureTouch touches[kMaxTouches];
    bool matched[kMaxTouches];  // rows of a candidate are the features it touched last step
    for (std::size_t c = begin; c < end; ++c) {
      const FeatureCandidate& cand = feature_candidates[c];
      const auto plate = static_cast<std::size_t>(feature_wall_of[cand.wall]);
      const std::uint32_t i = cand.particle;
      RowsFrozenSide frozen;
      frozen.rows = &rows;
      frozen.list = feature_row_list.data();
      frozen.begin = feature_row_start[c];
      frozen.end = feature_row_start[c + 1];
      const double x[3] = {p.pos_x[i], p.pos_y[i], p.pos_z[i]};
      // a liquid bridge's law keeps its contacts across a gap up to its rupture distance
      const double gap =
          any_bridge ? law_table[store.material[i] * nmat + walls[cand.wall].material.value].bridge_rupture : 0.0;
      const int n = feature_walls[plate]->touches(frames[plate], x, p.radius[i], frozen, touches, kMaxTouches, gap);
      const std::uint32_t live = frozen.end - frozen.begin;
      for (std::uint32_t k = 0; k < live && k < kMaxTouches; ++k) matched[k] = false;
      for (int q = 0; q < n; ++q) {
        const detail::FeatureTouch& tch = touches[q];
        bool found = false;
        for (std::uint32_t k = 0; k < live && !found; ++k) {
          const std::uint32_t r = feature_row_list[frozen.begin + k];
          if ((rows.key[r] & 0xffffffu) != tch.feature) continue;
          found = true;
          if (k < kMaxTouches) matched[k] = true;
          store_touch(rows, r, tch);
          if (tch.tunnelled && !rows.tunnelled[r]) {
            rows.tunnelled[r] = 1;
            ++out.tunnelled;
          }
        }
        if (!found && tch.overlap > 0.0) {  // at touch only
          FeatureBegin b{static_cast<std::uint32_t>(c), tch};
          for (std::uint32_t k = 0; k < live && tch.inherit != detail::kNoFeature; ++k) {
            const std::uint32_t r = feature_row_list[frozen.begin + k];
            if ((rows.key[r] & 0xffffffu) != tch.inherit) continue;
            b.inherited = true;
            for (std::size_t h = 0; h < kHandedOverHistory.size(); ++h) b.history[h] = (rows.*kHandedOverHistory[h])[r];
          }
          out.began.push_back(b);
        }
      }
      for (std::uint32_t k = 0; k < live; ++k)
        if (k >= kMaxTouches || !matched[k]) out.ended.push_back(feature_row_list[frozen.begin + k]);
    }
  });
}

void World::Impl::report_dropped_touches() {
  dropped_touches_seen.resize(feature_walls.size(), 0);
  dropped_touches_warned.resize(feature_walls.size(), 0);
  for (std::size_t k = 0; k < feature_walls.size(); ++k) {
    const std::uint64_t n = feature_walls[k]->dropped_touches() - dropped_touches_seen[k];  // by the dynamics
    // warned at the first and then each time the count doubles: a long run's log stays short
    if (n == 0 || n < 2 * dropped_touches_warned[k]) continue;
    dropped_touches_warned[k] = n;
    std::size_t wall = 0;
    while (wall < feature_wall_of.size() && feature_wall_of[wall] != static_cast<std::int32_t>(k)) ++wall;
    const std::string text = std::string(feature_walls[k]->kind_name()) + " wall " + std::to_string(wall) + ": " +
                             std::to_string(n) + " touching features beyond the " + std::to_string(kMaxTouches) +
                             " one sphere can hold (or a mesh's 64 nearby patches) left out by step " +
                             std::to_string(step) + " (warned again when the count doubles)";
    warnings.push_back(text);
    if (config.log) config.log(LogLevel::warning, text);
  }
}

void World::Impl::update_feature_rows() {
  report_dropped_touches();
  detail::LiveContacts& rows = feature_rows;
  scratch_rows.clear();
  for (const FeatureBlock& b : feature_blocks) {
    scratch_rows.insert(scratch_rows.end(), b.ended.begin(), b.ended.end());
    overlaps.tunnelled_contacts += b.tunnelled;
  }
  std::sort(scratch_rows.begin(), scratch_rows.end());
  for (std::uint32_t r : scratch_rows) {
    record_end(rows, r, true);
    if (lists.valid) lists_drop_row(rows, r);
  }
  rows.remove_rows(scratch_rows, [&](std::size_t from, std::size_t to) {
    if (lists.valid) lists_move_row(rows, from, to);
  });
  feature_rows_before = rows.size();
  const auto nmat = static_cast<std::uint32_t>(materials.size());
  for (const FeatureBlock& b : feature_blocks)  // block order: the row order is fixed by data
    for (const FeatureBegin& pb : b.began) {
      const FeatureCandidate& cand = feature_candidates[pb.candidate];
      const std::uint32_t i = cand.particle;
      const std::uint64_t key =
          (std::uint64_t{store.id[i]} << 32) | (std::uint64_t{cand.wall} << 24) | pb.touch.feature;
      rows.begin(i, cand.wall, store.material[i] * nmat + walls[cand.wall].material.value, key, pb.candidate, step);
      const std::size_t r = rows.size() - 1;
      const detail::FeatureTouch& t = pb.touch;
      store_touch(rows, r, t);
      rows.frozen_x[r] = t.frozen[0];
      rows.frozen_y[r] = t.frozen[1];
      rows.frozen_z[r] = t.frozen[2];
      if (pb.inherited) {
        for (std::size_t h = 0; h < kHandedOverHistory.size(); ++h) (rows.*kHandedOverHistory[h])[r] = pb.history[h];
      }
      if (t.tunnelled) {
        rows.tunnelled[r] = 1;
        ++overlaps.tunnelled_contacts;
      }
      if (lists.valid) lists_add_row(rows, r);
    }
  // a fixed row order for any thread count: rows are appended in block order above, and the
  // blocks' began lists are in candidate order within each block
}

void World::Impl::record_end(const detail::LiveContacts& rows, std::size_t r, bool wall) {
  events.push_back({ContactEvent::Type::end, view_of(rows, r, wall), step});
  const std::uint64_t k = rows.key[r];
  OverlapClass* cls = &overlaps.particle;
  double stud_height = INFINITY;
  if (wall) {
    const auto w = static_cast<std::uint32_t>((k >> 24) & 0xffu);
    const bool plate = w < feature_wall_of.size() && feature_wall_of[w] >= 0;
    cls = !plate
              ? &overlaps.wall
              : (std::isinf(feature_walls[static_cast<std::size_t>(feature_wall_of[w])]->feature_height(k & 0xffffffu))
                     ? &overlaps.plate_floor
                     : &overlaps.plate_stud);
    if (plate) stud_height = feature_walls[static_cast<std::size_t>(feature_wall_of[w])]->feature_height(k & 0xffffffu);
  }
  const std::int64_t i = index_of_id[k >> 32];
  const double radius = i >= 0 ? store.radius[static_cast<std::size_t>(i)] : 0.0;
  const double depth = peak_overlap(rows, r);
  ++cls->contacts;
  if (radius > 0.0) {
    cls->above_quarter_radius += depth > 0.25 * radius ? 1 : 0;
    cls->above_half_radius += depth > 0.5 * radius ? 1 : 0;
    cls->max_overlap_over_radius = std::max(cls->max_overlap_over_radius, depth / radius);
  }
  cls->above_stud_height += depth > stud_height ? 1 : 0;
}

}  // namespace dem
