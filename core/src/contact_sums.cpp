// The per-particle contact sums: each particle's force and torque from its live contacts, added in
// a fixed order set by stable ids (pair partners by id, then walls and plates by (wall, feature)),
// so no bit depends on the thread count, the kernel path or where rows sit in memory. With
// then_kick the closing half kick (and the air drag before it) runs on each particle block right
// after its sums: sums, drag and kick are one parallel pass.
//
// Each particle's entries come from the kept contact lists (contact_lists.hpp: made at the first
// sums after a rebuild, then updated as contacts begin, end and move), or, when a list overflowed
// (or a test asks), from per-step lists: every contact end bucketed by particle block, then per
// block a CSR sorted by the same order keys. Both give the same entries in the same order: the same
// bits (tests/determinism: ContactLists.*).
//
// Measured against this bucketing (2026-12-24, AMD EPYC, REF 600 g, 1 thread): per-particle lists
// of candidate slots made at each rebuild, read through each slot's row each step, cost 18 % more
// per step (66.7 vs 56.7 ms per 50 steps; branch-free 79 ms): a slot list has ~3x the entries of
// the live contacts, and the gathers, not the sorting, are what costs.
#include <algorithm>
#include <cmath>

#include "world_impl.hpp"

namespace dem {

void World::Impl::make_lists() {
  lists.reset(store.size());
  for (const detail::LiveContacts* rows : {&pair_rows, &wall_rows, &feature_rows})
    for (std::size_t r = 0; r < rows->size() && lists.valid; ++r) lists_add_row(*rows, r);
}

namespace {
/// One particle's sums over its entries [s0, s1) (pairs first, then walls and plates), in order.
struct SumColumns {
  kernels::ContactColumns pair, wall, plate;
};
inline void sum_entries(const SumColumns& k, const std::uint32_t* entry, std::uint32_t s0, std::uint32_t s1,
                        double out[6]) {
  double fx = 0, fy = 0, fz = 0, mx = 0, my = 0, mz = 0;  // 0 without contacts; the kick adds m g
  const kernels::ContactColumns& pc = k.pair;
  std::uint32_t e = s0;
  for (; e < s1 && (entry[e] & 3u) < 2u; ++e) {  // pairs: as a (tag 0) or as b (tag 1)
    const std::uint32_t r = entry[e] >> 2;
    if (entry[e] & 1u) {
      fx = fx - pc.fa_x[r];
      fy = fy - pc.fa_y[r];
      fz = fz - pc.fa_z[r];
      mx = mx + pc.tb_x[r];
      my = my + pc.tb_y[r];
      mz = mz + pc.tb_z[r];
    } else {
      fx = fx + pc.fa_x[r];
      fy = fy + pc.fa_y[r];
      fz = fz + pc.fa_z[r];
      mx = mx + pc.ta_x[r];
      my = my + pc.ta_y[r];
      mz = mz + pc.ta_z[r];
    }
  }
  for (; e < s1; ++e) {  // walls (tag 2) and plates (tag 3)
    const std::uint32_t r = entry[e] >> 2;
    const kernels::ContactColumns& c = (entry[e] & 3u) == 2u ? k.wall : k.plate;
    fx = fx + c.fa_x[r];
    fy = fy + c.fa_y[r];
    fz = fz + c.fa_z[r];
    mx = mx + c.ta_x[r];
    my = my + c.ta_y[r];
    mz = mz + c.ta_z[r];
  }
  out[0] = fx, out[1] = fy, out[2] = fz, out[3] = mx, out[4] = my, out[5] = mz;
}
}  // namespace

bool World::Impl::sum_contact_forces(bool then_kick) {
  detail::ParticleStore& q = store;
  const std::size_t n = q.size();
  const std::size_t nblocks = (n + kParticleBlock - 1) / kParticleBlock;
  const SumColumns columns{pair_rows.columns(), wall_rows.columns(), feature_rows.columns()};
  double *cx = q.contact_x.data(), *cy = q.contact_y.data(), *cz = q.contact_z.data();
  double *tx = q.torque_x.data(), *ty = q.torque_y.data(), *tz = q.torque_z.data();
  const bool drag = config.air_drag.enabled;
  std::vector<char> bad(nblocks, 0);
  auto finish_block = [&](std::size_t blk, std::size_t first, std::size_t last) {
    if (drag) add_air_drag(first, last);
    add_external_loads_to_sums(first, last);  // a host's loads, after the contacts and the drag
    if (then_kick) bad[blk] = kernels->kick(kick_args(0.5 * dt, true, first, last)) ? 1 : 0;
  };
  // With a quarter wedge's images (at the store's tail) the sums run first for every particle and
  // image, then each particle adds its images' sums, turned back, before its drag, loads and kick.
  const std::size_t n_real = real_count();
  const bool images = image_count > 0;
  auto finish_real_blocks = [&] {
    for_blocks(n_real, kParticleBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
      add_image_sums(first, last);
      finish_block(blk, first, last);
    });
  };
  auto any_bad = [&] {
    for (char b : bad)
      if (b) return true;
    return false;
  };
  // the kept lists (made once per rebuild, updated as contacts begin and end): no per-step work
  if (force_per_step_lists) lists.valid = false;
  if (!lists.valid && !lists.overflowed && !force_per_step_lists) make_lists();
  if (lists.valid) {
    const std::uint32_t* entry = lists.entry.data();
    const std::uint32_t* count = lists.count.data();
    for_blocks(n, kParticleBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i) {
        double f[6];
        const std::uint32_t s0 = static_cast<std::uint32_t>(i * detail::ContactLists::kCapacity);
        sum_entries(columns, entry, s0, s0 + count[i], f);
        cx[i] = f[0], cy[i] = f[1], cz[i] = f[2], tx[i] = f[3], ty[i] = f[4], tz[i] = f[5];
      }
      if (!images) finish_block(blk, first, last);
    });
    if (images) finish_real_blocks();
    return any_bad();
  }
  // per-step lists (after an overflow, or as the kept lists' oracle)
  // 1. every contact end (particle, entry = row << 2 | tag) bucketed by particle block; tags: 0
  //    pair as a, 1 pair as b, 2 wall, 3 plate. In parallel over chunks of rows: each chunk counts
  //    its ends per particle block, the offsets follow in (block, side, chunk) order, and each
  //    chunk writes its own ranges: the buckets come out exactly as a serial pass over the sides
  //    and rows would leave them (the order inside a particle's entries is set by keys anyway).
  struct Side {
    const detail::LiveContacts* rows;
    const std::uint32_t* particle;
    std::uint32_t tag;
  };
  const Side sides[4] = {{&pair_rows, pair_rows.a.data(), 0u},
                         {&pair_rows, pair_rows.b.data(), 1u},
                         {&wall_rows, wall_rows.a.data(), 2u},
                         {&feature_rows, feature_rows.a.data(), 3u}};
  struct Chunk {
    std::uint32_t side;
    std::size_t begin, end;
  };
  std::vector<Chunk> chunks;
  for (std::uint32_t s = 0; s < 4; ++s)
    for (std::size_t r = 0; r < sides[s].rows->size(); r += kChunk)
      chunks.push_back({s, r, std::min(sides[s].rows->size(), r + kChunk)});
  std::vector<std::uint32_t> at(chunks.size() * nblocks, 0);  // counts, then write offsets
  for_blocks(chunks.size(), 1, [&](std::size_t c, std::size_t, std::size_t) {
    std::uint32_t* count = at.data() + c * nblocks;
    const Chunk& k = chunks[c];
    for (std::size_t r = k.begin; r < k.end; ++r) ++count[sides[k.side].particle[r] / kParticleBlock];
  });
  touch_start.assign(nblocks + 1, 0);
  std::uint32_t running = 0;
  for (std::size_t b = 0; b < nblocks; ++b) {
    touch_start[b] = running;
    for (std::size_t c = 0; c < chunks.size(); ++c) {
      const std::uint32_t n_in = at[c * nblocks + b];
      at[c * nblocks + b] = running;
      running += n_in;
    }
  }
  touch_start[nblocks] = running;
  const std::uint32_t total = running;
  touch_particle.resize(total);
  touch_entry.resize(2 * static_cast<std::size_t>(total));  // [0, total): bucketed; [total, 2 total): per particle
  for_blocks(chunks.size(), 1, [&](std::size_t c, std::size_t, std::size_t) {
    std::uint32_t* fill = at.data() + c * nblocks;
    const Chunk& k = chunks[c];
    for (std::size_t r = k.begin; r < k.end; ++r) {
      const std::uint32_t i = sides[k.side].particle[r], to = fill[i / kParticleBlock]++;
      touch_particle[to] = i;
      touch_entry[to] = static_cast<std::uint32_t>(r << 2) | sides[k.side].tag;
    }
  });
  // 2. per block, in parallel: the block's particles' entries in a fixed order given by stable
  //    ids (pair partners by id, then walls and plates by (wall, feature)), then the sums. Each
  //    entry's order key is read once, as it joins its particle's list; the pairs come first, so
  //    the pair loop reads the pair rows' columns alone.
  const std::uint64_t* keys[4] = {pair_rows.key.data(), pair_rows.key.data(), wall_rows.key.data(),
                                  feature_rows.key.data()};
  auto order_key = [&](std::uint32_t e) { return detail::ContactLists::order_key(e & 3u, keys[e & 3u][e >> 2]); };
  for_blocks(n, kParticleBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
    const std::uint32_t b0 = touch_start[blk], b1 = touch_start[blk + 1];
    static thread_local std::vector<std::uint32_t> start, fill;  // local CSR of this block
    static thread_local std::vector<std::uint64_t> okey;         // each entry's order key
    start.assign(last - first + 1, 0);
    for (std::uint32_t k = b0; k < b1; ++k) ++start[touch_particle[k] - first + 1];
    for (std::size_t i = 0; i + 1 < start.size(); ++i) start[i + 1] += start[i];
    std::uint32_t* entry = touch_entry.data() + total + b0;
    okey.resize(b1 - b0);
    fill.assign(start.begin(), start.end() - 1);
    for (std::uint32_t k = b0; k < b1; ++k) {
      const std::uint32_t at = fill[touch_particle[k] - first]++;
      entry[at] = touch_entry[k];
      okey[at] = order_key(touch_entry[k]);
    }
    for (std::size_t i = first; i < last; ++i) {
      const std::uint32_t s0 = start[i - first], s1 = start[i - first + 1];
      for (std::uint32_t e = s0 + 1; e < s1; ++e) {  // segments are short: insertion sort
        const std::uint32_t v = entry[e];
        const std::uint64_t key = okey[e];
        std::uint32_t j = e;
        for (; j > s0 && okey[j - 1] > key; --j) {
          entry[j] = entry[j - 1];
          okey[j] = okey[j - 1];
        }
        entry[j] = v;
        okey[j] = key;
      }
      double f[6];
      sum_entries(columns, entry, s0, s1, f);
      cx[i] = f[0], cy[i] = f[1], cz[i] = f[2], tx[i] = f[3], ty[i] = f[4], tz[i] = f[5];
    }
    if (!images) finish_block(blk, first, last);
  });
  if (images) finish_real_blocks();
  return any_bad();
}

}  // namespace dem
