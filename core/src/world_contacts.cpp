// Neighbour upkeep: re-sort by cell, removal of lost particles, candidate slots, and the carrying
// of contact history across rebuilds by stable-id keys. Also contact events and views.
#include <algorithm>
#include <cmath>

#include "world_impl.hpp"

namespace dem {

namespace {
constexpr std::uint64_t pair_key(std::uint32_t lo, std::uint32_t hi) {
  return (std::uint64_t{lo} << 32) | hi;
}
constexpr std::uint64_t wall_key(std::uint32_t id, std::uint32_t wall, std::uint32_t feature) {
  return (std::uint64_t{id} << 32) | (std::uint64_t{wall} << 24) | feature;
}

constexpr std::size_t kWallChunk = 4096;

template <class Column>
void permute(Column& c, const std::vector<std::uint32_t>& order) {
  Column out(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = c[order[i]];
  c.swap(out);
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

ContactView World::Impl::view_of(const detail::ContactSlots& s, std::size_t i, bool wall) const {
  ContactView v;
  v.contact_id = s.contact_id[i];
  const std::uint64_t k = s.key[i];
  v.a = ParticleId{static_cast<std::uint32_t>(k >> 32)};
  if (wall) {
    v.kind = ContactKind::particle_wall;
    v.wall = WallId{static_cast<std::uint32_t>((k >> 24) & 0xffu)};
    v.feature = static_cast<std::uint32_t>(k & 0xffffffu);
  } else {
    v.b = ParticleId{static_cast<std::uint32_t>(k & 0xffffffffu)};
  }
  v.overlap = s.overlap[i];
  v.overlap_max = s.overlap_max[i];
  v.normal = {s.nx[i], s.ny[i], s.nz[i]};
  v.normal_force = s.normal_force[i];
  v.tangential_force = {s.fa_x[i] + s.normal_force[i] * s.nx[i], s.fa_y[i] + s.normal_force[i] * s.ny[i],
                        s.fa_z[i] + s.normal_force[i] * s.nz[i]};
  v.relative_velocity = {s.vr_x[i], s.vr_y[i], s.vr_z[i]};
  v.start_step = s.start_step[i];
  v.max_normal_force = s.max_normal_force[i];
  v.impact_speed = s.impact_speed[i];
  v.dissipated_work = s.work[i];
  return v;
}

void World::Impl::rebuild() {
  detail::ParticleStore& p = store;
  // 1. particles whose centre left the domain are removed and recorded, never dropped silently
  std::vector<std::uint32_t> keep;
  keep.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (inside(config, p.pos_x[i], p.pos_y[i], p.pos_z[i])) {
      keep.push_back(static_cast<std::uint32_t>(i));
    } else {
      lost.push_back({ParticleId{p.id[i]}, step, {p.pos_x[i], p.pos_y[i], p.pos_z[i]},
                      {p.vel_x[i], p.vel_y[i], p.vel_z[i]}});
      index_of_id[p.id[i]] = -1;
    }
  }
  if (keep.size() != p.size()) p.for_each_column([&](auto& c) { permute(c, keep); });

  // 2. re-sort by (cell, id) for locality
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double lo[3] = {config.domain_min.x, config.domain_min.y, config.domain_min.z};
  const double hi[3] = {config.domain_max.x, config.domain_max.y, config.domain_max.z};
  const double extra = config.interaction_range + skin;
  detail::configure_grid(grid, lo, hi, std::max(2.0 * r_max + extra, 1e-9));
  const std::vector<std::uint32_t> order = detail::sorted_order(grid, p);
  p.for_each_column([&](auto& c) { permute(c, order); });
  for (std::size_t i = 0; i < p.size(); ++i) index_of_id[p.id[i]] = static_cast<std::int64_t>(i);
  detail::index_cells(grid, p);

  // 3. candidate slots
  detail::ContactSlots old_pairs = std::move(pair_slots), old_walls = std::move(wall_slots);
  pair_slots = {};
  wall_slots = {};
  std::vector<std::uint32_t> ca, cb;
  detail::candidate_pairs(grid, p, extra, ca, cb);
  const std::size_t nmat = materials.size();
  pair_slots.resize(ca.size());
  for (std::size_t s = 0; s < ca.size(); ++s) {
    pair_slots.a[s] = ca[s];
    pair_slots.b[s] = cb[s];
    pair_slots.law[s] = p.material[ca[s]] * static_cast<std::uint32_t>(nmat) + p.material[cb[s]];
    pair_slots.key[s] = pair_key(p.id[ca[s]], p.id[cb[s]]);
  }
  // wall slots are wall-major (one wall's geometry per chunk), particles ascending within a wall
  std::vector<std::uint32_t> wa, wb;
  wall_chunks.clear();
  for (std::size_t wi = 0; wi < walls_now.size(); ++wi) {
    const std::size_t first = wa.size();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const kernels::WallTouch t =
          kernels::wall_touch_reference(walls_now[wi], p.pos_x[i], p.pos_y[i], p.pos_z[i], p.radius[i], extra);
      if (t.overlap > -extra) {
        wa.push_back(static_cast<std::uint32_t>(i));
        wb.push_back(static_cast<std::uint32_t>(wi));
      }
    }
    for (std::size_t c = first; c < wa.size(); c += kWallChunk)
      wall_chunks.push_back({static_cast<std::uint32_t>(wi), c, std::min(wa.size(), c + kWallChunk)});
  }
  wall_slots.resize(wa.size());
  for (std::size_t s = 0; s < wa.size(); ++s) {
    wall_slots.a[s] = wa[s];
    wall_slots.b[s] = wb[s];
    wall_slots.law[s] = p.material[wa[s]] * static_cast<std::uint32_t>(nmat) + walls[wb[s]].material.value;
    wall_slots.key[s] = wall_key(p.id[wa[s]], wb[s], 0);
  }

  // 4. pair adjacency by partner id (to find a contact's new slot from its key)
  const std::size_t n = p.size();
  auto& pa = pair_adjacency;
  pa.start.assign(n + 1, 0);
  for (std::size_t s = 0; s < ca.size(); ++s) {
    ++pa.start[ca[s] + 1];
    ++pa.start[cb[s] + 1];
  }
  for (std::size_t i = 0; i < n; ++i) pa.start[i + 1] += pa.start[i];
  pa.entry.assign(pa.start[n], 0);
  {
    std::vector<std::uint32_t> fill(pa.start.begin(), pa.start.end() - 1);
    for (std::size_t s = 0; s < ca.size(); ++s) {
      pa.entry[fill[ca[s]]++] = static_cast<std::uint32_t>(s << 1);
      pa.entry[fill[cb[s]]++] = static_cast<std::uint32_t>((s << 1) | 1u);
    }
  }
  auto partner_id = [&](std::uint32_t e) {
    const std::uint32_t s = e >> 1;
    return p.id[(e & 1u) ? pair_slots.a[s] : pair_slots.b[s]];
  };
  for (std::size_t i = 0; i < n; ++i)
    std::sort(pa.entry.begin() + pa.start[i], pa.entry.begin() + pa.start[i + 1],
              [&](std::uint32_t l, std::uint32_t r) { return partner_id(l) < partner_id(r); });
  // 5. carry the history of live contacts by key; a live contact with no slot has separated
  for (std::size_t s = 0; s < old_pairs.size(); ++s) {
    if (!old_pairs.active[s]) continue;
    const std::uint64_t k = old_pairs.key[s];
    const std::int64_t ia = index_of_id[k >> 32], ib = index_of_id[k & 0xffffffffu];
    bool carried = false;
    if (ia >= 0 && ib >= 0) {
      for (std::uint32_t e = pa.start[ia]; e < pa.start[ia + 1]; ++e) {
        const std::uint32_t slot = pa.entry[e] >> 1;
        if (!(pa.entry[e] & 1u) && pair_slots.b[slot] == static_cast<std::uint32_t>(ib)) {
          pair_slots.copy_history(slot, old_pairs, s);
          carried = true;
          break;
        }
      }
    }
    if (!carried) events.push_back({ContactEvent::Type::end, view_of(old_pairs, s, false), step});
  }
  for (std::size_t s = 0; s < old_walls.size(); ++s) {
    if (!old_walls.active[s]) continue;
    const std::uint64_t k = old_walls.key[s];
    const std::int64_t ia = index_of_id[k >> 32];
    bool carried = false;
    if (ia >= 0) {  // wall-major slots, particle index ascending within a wall: binary search
      const auto wall = static_cast<std::uint32_t>((k >> 24) & 0xffu);
      auto first = std::lower_bound(wb.begin(), wb.end(), wall);
      auto last = std::upper_bound(first, wb.end(), wall);
      const auto lo = wa.begin() + (first - wb.begin()), hi = wa.begin() + (last - wb.begin());
      const auto it = std::lower_bound(lo, hi, static_cast<std::uint32_t>(ia));
      for (auto jt = it; jt != hi && *jt == static_cast<std::uint32_t>(ia); ++jt) {
        const auto slot = static_cast<std::size_t>(jt - wa.begin());
        if (wall_slots.key[slot] == k) {
          wall_slots.copy_history(slot, old_walls, s);
          carried = true;
          break;
        }
      }
    }
    if (!carried) events.push_back({ContactEvent::Type::end, view_of(old_walls, s, true), step});
  }

  p.ref_x = p.pos_x;
  p.ref_y = p.pos_y;
  p.ref_z = p.pos_z;
  rebuild_step = step;
  rebuild_needed = false;
  ++phase.rebuilds;
}

void World::Impl::finish_events() {
  auto collect = [&](detail::ContactSlots& s, std::vector<BlockLists>& blocks, bool wall) {
    std::vector<std::uint32_t> began;
    for (BlockLists& b : blocks) began.insert(began.end(), b.began.begin(), b.began.begin() + b.n_began);
    std::sort(began.begin(), began.end(), [&](std::uint32_t l, std::uint32_t r) { return s.key[l] < s.key[r]; });
    for (std::uint32_t i : began) {
      s.contact_id[i] = next_contact_id++;
      events.push_back({ContactEvent::Type::begin, view_of(s, i, wall), step});
    }
    for (BlockLists& b : blocks) {
      for (std::size_t k = 0; k < b.n_ended; ++k) events.push_back({ContactEvent::Type::end, view_of(s, b.ended[k], wall), step});
      b.n_began = b.n_ended = 0;
    }
  };
  collect(pair_slots, pair_blocks, false);
  collect(wall_slots, wall_blocks, true);
  std::sort(events.begin(), events.end(), [](const ContactEvent& l, const ContactEvent& r) {
    if (l.contact.kind != r.contact.kind) return l.contact.kind < r.contact.kind;
    if (l.contact.a != r.contact.a) return l.contact.a < r.contact.a;
    if (l.contact.kind == ContactKind::particle_particle) return l.contact.b < r.contact.b;
    if (l.contact.wall.value != r.contact.wall.value) return l.contact.wall.value < r.contact.wall.value;
    return l.contact.feature < r.contact.feature;
  });
}

std::vector<ContactView> World::contacts() const {
  const Impl& w = *impl_;
  std::vector<ContactView> out;
  for (int pass = 0; pass < 2; ++pass) {
    const detail::ContactSlots& s = pass == 0 ? w.pair_slots : w.wall_slots;
    std::vector<std::size_t> live;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.active[i]) live.push_back(i);
    std::sort(live.begin(), live.end(), [&](std::size_t l, std::size_t r) { return s.key[l] < s.key[r]; });
    for (std::size_t i : live) out.push_back(w.view_of(s, i, pass == 1));
  }
  return out;
}

}  // namespace dem
