// The quarter wedge (WorldConfig::quarter_wedge): a vessel that is the same after a quarter turn
// about the z axis (a spheronizer: cylinder, floor and cross-hatched plate centred on the axis) is
// run as its wedge x > 0, y >= 0 with rotationally periodic sides, as MercuryDPM's
// AngledPeriodicBoundary does. A quarter turn about z is exact in floating point (swaps and signs),
// so an image is its particle's exact copy.
//
//   fold (each rebuild, first): a particle that left the wedge is turned back into it (position,
//     velocity, spin, forces); every live contact it has is re-keyed and its vectors (spring,
//     rolling spring, peak point, frozen side, last outputs) turned with it, so no history is lost.
//   images (each rebuild, after the re-sort): a particle within the candidate reach of the wedge
//     after k quarter turns (k = 1: near the side y = 0; 3: near x = 0; 2: near the axis) gets an
//     image at the store's tail, id = its id | k << 30. Images are never integrated: after each
//     drift they are copied again from their particles, turned.
//   contacts across the sides: a pair (a, image k of b) is a candidate only if a's id is below
//     b's (one row per contact: the mirrored pair (b, image -k of a) is the same contact); a
//     particle's contact with its own image is kept for k = 1 (k = 3 is the same contact seen from
//     the image). The law runs on such a row as on any other; the image's sum is turned back and
//     added to its particle's after the particle's own (a fixed order: the bits do not depend on
//     the thread count).
//   the one contact a wedge cannot hold: a particle closer to the axis than its radius would touch
//     its own half-turn image (k = 2) across the axis; such candidates are counted
//     (World::Impl::wedge_axis_skipped) and reported as a warning, never silently dropped. A
//     spheronizer's axial stud keeps every pellet's centre further out.
#include <algorithm>
#include <cmath>
#include <string>

#include "world_impl.hpp"

namespace dem {

namespace {
/// (x, y) turned by k quarter turns counter-clockwise about z (exact).
inline void turn(int k, double& x, double& y) {
  const double a = x, b = y;
  switch (k & 3) {
    case 1:
      x = -b, y = a;
      break;
    case 2:
      x = -a, y = -b;
      break;
    case 3:
      x = b, y = -a;
      break;
    default:
      break;
  }
}
/// The wedge: x > 0 and y >= 0 (the side y = 0 belongs to it, x = 0 to the next quarter), or the axis.
inline bool in_wedge(double x, double y) { return (x > 0.0 && y >= 0.0) || (x == 0.0 && y == 0.0); }
/// The quarter turns that bring (x, y) into the wedge (0 for a non-finite point: the health check names it).
inline int turns_into_wedge(double x, double y) {
  for (int k = 0; k < 4; ++k) {
    double u = x, v = y;
    turn(k, u, v);
    if (in_wedge(u, v)) return k;
  }
  return 0;
}
constexpr std::uint64_t pair_key(std::uint32_t lo, std::uint32_t hi) { return (std::uint64_t{lo} << 32) | hi; }

/// Turns a row's vectors (state and last outputs) by k quarter turns.
void turn_row(detail::LiveContacts& c, std::size_t r, int k) {
  auto t = [&](detail::AlignedVector<double>& x, detail::AlignedVector<double>& y) { turn(k, x[r], y[r]); };
  t(c.spring_x, c.spring_y);
  t(c.peak_x, c.peak_y);
  t(c.nx, c.ny);
  t(c.fa_x, c.fa_y);
  t(c.ta_x, c.ta_y);
  t(c.tb_x, c.tb_y);
  t(c.vr_x, c.vr_y);
  t(c.rolling_x, c.rolling_y);
  t(c.rolling_torque_x, c.rolling_torque_y);
  t(c.uw_x, c.uw_y);
  t(c.frozen_x, c.frozen_y);
}
}  // namespace

std::int64_t World::Impl::index_of_partner(std::uint32_t id) const {
  const std::uint32_t source = id & kSourceIdMask, k = id >> kImageShift;
  const std::int64_t i = source < index_of_id.size() ? index_of_id[source] : -1;
  if (k == 0 || i < 0) return i;
  const std::size_t at = static_cast<std::size_t>(i) * 3 + (k - 1);
  return at < image_of.size() ? image_of[at] : -1;
}

void World::Impl::drop_images() {
  if (image_count == 0) return;
  const std::size_t n = real_count();
  store.for_each_column([&](auto& c) { c.resize(n); });
  image_count = 0;
  image_source.clear();
  image_turns.clear();
  image_of.clear();
}

double World::Impl::wedge_outside2() {
  const detail::ParticleStore& p = store;
  const std::size_t n = real_count(), nb = (n + kParticleBlock - 1) / kParticleBlock;
  std::vector<double> block_max(nb, 0.0);
  for_blocks(n, kParticleBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
    double m = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      const double dx = std::min(p.pos_x[i], 0.0), dy = std::min(p.pos_y[i], 0.0);
      m = std::max(m, dx * dx + dy * dy);
    }
    block_max[blk] = m;
  });
  double m = 0.0;
  for (double b : block_max) m = std::max(m, b);
  return m;
}

void World::Impl::fold_into_wedge() {
  detail::ParticleStore& p = store;
  const std::size_t n = p.size();  // images were dropped
  scratch_turns.assign(n, 0);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    const int k = turns_into_wedge(p.pos_x[i], p.pos_y[i]);
    if (k == 0) continue;
    any = true;
    scratch_turns[i] = static_cast<std::uint8_t>(k);
    turn(k, p.pos_x[i], p.pos_y[i]);
    turn(k, p.vel_x[i], p.vel_y[i]);
    turn(k, p.omega_x[i], p.omega_y[i]);
    turn(k, p.force_x[i], p.force_y[i]);
    turn(k, p.contact_x[i], p.contact_y[i]);
    turn(k, p.torque_x[i], p.torque_y[i]);
    turn(k, p.ref_x[i], p.ref_y[i]);
    // a host's loads by stable id (force, torque): in the particle's frame, turned with it
    for (std::vector<double>* loads : {&load_kept, &load_next}) {
      const std::size_t at = 6 * std::size_t{p.id[i]};
      if (at + 6 <= loads->size()) {
        turn(k, (*loads)[at], (*loads)[at + 1]);
        turn(k, (*loads)[at + 3], (*loads)[at + 4]);
      }
    }
    ++wedge_crossings;
  }
  if (!any) return;
  auto turns_of = [&](std::uint32_t id) -> int {
    const std::int64_t j = id < index_of_id.size() ? index_of_id[id] : -1;
    return j >= 0 && static_cast<std::size_t>(j) < n ? scratch_turns[static_cast<std::size_t>(j)] : 0;
  };
  // pairs: (a, image kb of b) with a turned by ca and b by cb is (a', image kb + ca - cb of b')
  for (std::size_t r = 0; r < pair_rows.size(); ++r) {
    const std::uint64_t key = pair_rows.key[r];
    const auto ida = static_cast<std::uint32_t>(key >> 32), partner = static_cast<std::uint32_t>(key & 0xffffffffu);
    const std::uint32_t source = partner & kSourceIdMask;
    const int ca = turns_of(ida), cb = turns_of(source);
    if (ca == 0 && cb == 0) continue;
    const auto kb = static_cast<int>(partner >> kImageShift);
    const auto k = static_cast<std::uint32_t>((kb + ca + 4 - cb) & 3);
    pair_rows.key[r] = pair_key(ida, source | (k << kImageShift));
    turn_row(pair_rows, r, ca);
    ++wedge_turned_rows;
  }
  for (std::size_t r = 0; r < wall_rows.size(); ++r)
    if (const int ca = turns_of(static_cast<std::uint32_t>(wall_rows.key[r] >> 32)); ca != 0) {
      turn_row(wall_rows, r, ca);
      ++wedge_turned_rows;
    }
  for (std::size_t r = 0; r < feature_rows.size(); ++r) {
    const std::uint64_t key = feature_rows.key[r];
    const int ca = turns_of(static_cast<std::uint32_t>(key >> 32));
    if (ca == 0) continue;
    const auto wall = static_cast<std::size_t>((key >> 24) & 0xffu);
    const std::int64_t f = feature_walls[static_cast<std::size_t>(feature_wall_of[wall])]->feature_turned(
        static_cast<std::uint32_t>(key & 0xffffffu), ca);
    // every feature wall of a wedge has this symmetry (refused at its addition otherwise)
    feature_rows.key[r] = (key & ~std::uint64_t{0xffffff}) | static_cast<std::uint64_t>(f < 0 ? 0 : f);
    turn_row(feature_rows, r, ca);
    ++wedge_turned_rows;
  }
}

void World::Impl::make_images(double reach) {
  detail::ParticleStore& p = store;
  const std::size_t n = p.size();
  image_of.assign(3 * n, -1);
  image_source.clear();
  image_turns.clear();
  const double reach2 = reach * reach;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 1; k <= 3; ++k) {
      double x = p.pos_x[i], y = p.pos_y[i];
      turn(k, x, y);
      const double dx = std::min(x, 0.0), dy = std::min(y, 0.0);  // distance to the wedge's closure
      if (dx * dx + dy * dy <= reach2) {
        image_source.push_back(static_cast<std::uint32_t>(i));
        image_turns.push_back(static_cast<std::uint8_t>(k));
      }
    }
  image_count = image_source.size();
  p.for_each_column([&](auto& c) { c.resize(n + image_count); });
  for (std::size_t g = 0; g < image_count; ++g) {
    const std::size_t i = image_source[g], j = n + g;
    const int k = image_turns[g];
    image_of[3 * i + static_cast<std::size_t>(k - 1)] = static_cast<std::int64_t>(j);
    p.radius[j] = p.radius[i];
    p.mass[j] = p.mass[i];
    p.inv_mass[j] = p.inv_mass[i];
    p.inv_inertia[j] = p.inv_inertia[i];
    p.material[j] = p.material[i];
    p.id[j] = p.id[i] | (static_cast<std::uint32_t>(k) << kImageShift);
    p.force_x[j] = p.force_y[j] = p.force_z[j] = 0.0;
    p.contact_x[j] = p.contact_y[j] = p.contact_z[j] = 0.0;
    p.torque_x[j] = p.torque_y[j] = p.torque_z[j] = 0.0;
  }
  refresh_images();
  for (std::size_t j = n; j < n + image_count; ++j)
    p.ref_x[j] = p.pos_x[j], p.ref_y[j] = p.pos_y[j], p.ref_z[j] = p.pos_z[j];
}

void World::Impl::refresh_images() {
  if (image_count == 0) return;
  detail::ParticleStore& p = store;
  const std::size_t n = real_count();
  for_blocks(image_count, kParticleBlock, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t g = first; g < last; ++g) {
      const std::size_t i = image_source[g], j = n + g;
      const int k = image_turns[g];
      double x = p.pos_x[i], y = p.pos_y[i], vx = p.vel_x[i], vy = p.vel_y[i], wx = p.omega_x[i], wy = p.omega_y[i];
      turn(k, x, y);
      turn(k, vx, vy);
      turn(k, wx, wy);
      p.pos_x[j] = x, p.pos_y[j] = y, p.pos_z[j] = p.pos_z[i];
      p.vel_x[j] = vx, p.vel_y[j] = vy, p.vel_z[j] = p.vel_z[i];
      p.omega_x[j] = wx, p.omega_y[j] = wy, p.omega_z[j] = p.omega_z[i];
    }
  });
}

void World::Impl::image_pairs(double extra, CellBlockPairs& out) {
  out.a.clear();
  out.b.clear();
  out.gap.clear();
  const detail::ParticleStore& p = store;
  const detail::CellGrid& g = grid;
  const std::size_t n = real_count();
  std::uint64_t skipped = 0;
  for (std::size_t j = n; j < n + image_count; ++j) {
    const std::uint32_t source_id = p.id[j] & kSourceIdMask, k = p.id[j] >> kImageShift;
    const double x = p.pos_x[j], y = p.pos_y[j], z = p.pos_z[j], rj = p.radius[j];
    std::int64_t c[3];
    const double at[3] = {x, y, z};
    for (int d = 0; d < 3; ++d) {
      const double f = std::floor((at[d] - g.origin[d]) / g.cell_size);
      c[d] = !(f >= 0.0) ? 0 : std::min<std::int64_t>(static_cast<std::int64_t>(f), g.dims[d] - 1);
    }
    // the 3 x 3 rows of cells round the image's (clamped) cell, each x-row a key range
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t cy = c[1] + dy, cz = c[2] + dz;
        if (cy < 0 || cy >= g.dims[1] || cz < 0 || cz >= g.dims[2]) continue;
        const std::int64_t row = g.dims[0] * (cy + g.dims[1] * cz);
        const auto lo = static_cast<std::uint64_t>(row + std::max<std::int64_t>(c[0] - 1, 0)),
                   hi = static_cast<std::uint64_t>(row + std::min<std::int64_t>(c[0] + 1, g.dims[0] - 1));
        const auto first = std::lower_bound(g.cell_key.begin(), g.cell_key.end(), lo) - g.cell_key.begin();
        const auto last = std::upper_bound(g.cell_key.begin(), g.cell_key.end(), hi) - g.cell_key.begin();
        if (first >= last) continue;
        for (std::uint32_t i = g.cell_start[static_cast<std::size_t>(first)];
             i < g.cell_start[static_cast<std::size_t>(last)]; ++i) {
          const std::uint32_t ida = p.id[i];
          // the mirrored pair (b, image -k of a) holds the pair of a lower id; a particle and its own
          // image: k = 1 only (k = 3 is the same contact; k = 2 cannot be held, counted when touching)
          const bool own = ida == source_id;
          if (ida > source_id || (own && k == 3)) continue;
          const double ex = x - p.pos_x[i], ey = y - p.pos_y[i], ez = z - p.pos_z[i];
          const double d2 = ex * ex + ey * ey + ez * ez, touch = p.radius[i] + rj, reach = p.radius[i] + extra + rj;
          if (own && k == 2) {
            skipped += d2 < touch * touch ? 1 : 0;
            continue;
          }
          if (!(d2 < reach * reach)) continue;
          out.a.push_back(i);
          out.b.push_back(static_cast<std::uint32_t>(j));
          out.gap.push_back(std::sqrt(d2) - touch);
        }
      }
  }
  wedge_axis_skipped += skipped;
}

void World::Impl::add_image_sums(std::size_t first, std::size_t last) {
  detail::ParticleStore& p = store;
  for (std::size_t i = first; i < last; ++i)
    for (std::size_t k = 1; k <= 3; ++k) {
      const std::int64_t g = image_of[3 * i + k - 1];
      if (g < 0) continue;
      const auto j = static_cast<std::size_t>(g);
      // the image's sum turned back by -k quarter turns
      double fx = p.contact_x[j], fy = p.contact_y[j], tx = p.torque_x[j], ty = p.torque_y[j];
      turn(4 - static_cast<int>(k), fx, fy);
      turn(4 - static_cast<int>(k), tx, ty);
      p.contact_x[i] += fx;
      p.contact_y[i] += fy;
      p.contact_z[i] += p.contact_z[j];
      p.torque_x[i] += tx;
      p.torque_y[i] += ty;
      p.torque_z[i] += p.torque_z[j];
    }
}

void World::Impl::report_wedge_axis() {
  // once, then each time the count has doubled (a long run does not fill the warnings)
  if (wedge_axis_skipped == 0 || wedge_axis_skipped < std::max<std::uint64_t>(1, 2 * wedge_axis_warned)) return;
  wedge_axis_warned = wedge_axis_skipped;
  const std::string m = "quarter wedge: " + std::to_string(wedge_axis_skipped) +
                        " candidate contacts of a particle with its own half-turn image across the axis were left "
                        "out (a centre closer to the z axis than its radius): keep particles off the axis (an axial "
                        "stud or core)";
  warnings.push_back(m);
  if (config.log) config.log(LogLevel::warning, m);
}

}  // namespace dem
