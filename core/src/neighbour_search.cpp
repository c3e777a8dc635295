#include "neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dem::detail {

void configure_grid(CellGrid& grid, const double lo[3], const double hi[3], double cell_size) {
  // keys must stay below 2^36 (the radix sort's three 12-bit passes): grow the cells if needed
  const double volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  cell_size = std::max(cell_size, std::cbrt(volume / 4.0e9));
  grid.cell_size = cell_size;
  for (int d = 0; d < 3; ++d) {
    grid.origin[d] = lo[d];
    grid.dims[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((hi[d] - lo[d]) / cell_size)));
  }
}

namespace {
std::int64_t cell_coord(const CellGrid& g, int d, double x) {
  const double c = std::floor((x - g.origin[d]) / g.cell_size);
  if (!(c >= 0.0)) return 0;
  return std::min<std::int64_t>(static_cast<std::int64_t>(c), g.dims[d] - 1);
}
}  // namespace

std::uint64_t cell_key_of(const CellGrid& g, double x, double y, double z) {
  const std::int64_t ix = cell_coord(g, 0, x), iy = cell_coord(g, 1, y), iz = cell_coord(g, 2, z);
  return static_cast<std::uint64_t>(ix + g.dims[0] * (iy + g.dims[1] * iz));
}

void cell_keys(const CellGrid& grid, const ParticleStore& s, std::vector<std::uint64_t>& key, const BlockRunner& run) {
  key.resize(s.size());
  run(s.size(), 4096, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) key[i] = cell_key_of(grid, s.pos_x[i], s.pos_y[i], s.pos_z[i]);
  });
}

std::vector<std::uint32_t> sorted_order(const std::vector<std::uint64_t>& key,
                                        const std::vector<std::int64_t>& index_of_id, const BlockRunner& run) {
  // Stable LSD radix sort by cell key of the particles taken in id order: the result is sorted by
  // (cell key, id) in O(n) (3 passes of 12 bits; cell keys are below 2^36, see configure_grid). Each pass: every block
  // of the current order counts its digits, the offsets follow in (digit, block) order, every block scatters its own
  // elements: what one serial pass would leave.
  const std::size_t n = key.size();
  std::vector<std::uint32_t> by_id, tmp(n);
  by_id.reserve(n);
  for (std::int64_t i : index_of_id)
    if (i >= 0) by_id.push_back(static_cast<std::uint32_t>(i));
  constexpr int kBits = 12;  // fewer, wider-digit passes for small keys measured slower (2026-12-24)
  constexpr std::size_t buckets = std::size_t{1} << kBits, mask = buckets - 1;
  constexpr int passes = 3, digit_bits = kBits;
  constexpr std::size_t kBlock = 8192;
  const std::size_t nblocks = (n + kBlock - 1) / kBlock;
  std::vector<std::uint32_t> count(nblocks * buckets);
  for (int pass = 0; pass < passes; ++pass) {
    const int shift = pass * digit_bits;
    std::fill(count.begin(), count.end(), 0u);
    run(n, kBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
      std::uint32_t* c = count.data() + blk * buckets;
      for (std::size_t k = first; k < last; ++k) ++c[(key[by_id[k]] >> shift) & mask];
    });
    std::uint32_t sum = 0;
    for (std::size_t d = 0; d < buckets; ++d)
      for (std::size_t blk = 0; blk < nblocks; ++blk) {
        const std::uint32_t v = count[blk * buckets + d];
        count[blk * buckets + d] = sum;
        sum += v;
      }
    run(n, kBlock, [&](std::size_t blk, std::size_t first, std::size_t last) {
      std::uint32_t* c = count.data() + blk * buckets;
      for (std::size_t k = first; k < last; ++k) {
        const std::uint32_t i = by_id[k];
        tmp[c[(key[i] >> shift) & mask]++] = i;
      }
    });
    by_id.swap(tmp);
  }
  return by_id;
}

void index_cells(CellGrid& grid, const std::vector<std::uint64_t>& sorted_key) {
  grid.cell_key.clear();
  grid.cell_start.clear();
  grid.cell_x.clear();
  grid.cell_y.clear();
  grid.cell_z.clear();
  const std::size_t n = sorted_key.size();
  const auto nx = static_cast<std::uint64_t>(grid.dims[0]), ny = static_cast<std::uint64_t>(grid.dims[1]);
  std::uint64_t previous = ~std::uint64_t{0};
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t k = sorted_key[i];
    if (k != previous) {  // key = ix + nx (iy + ny iz), each coordinate clamped into the grid
      grid.cell_key.push_back(k);
      grid.cell_x.push_back(static_cast<std::int32_t>(k % nx));
      grid.cell_y.push_back(static_cast<std::int32_t>((k / nx) % ny));
      grid.cell_z.push_back(static_cast<std::int32_t>(k / (nx * ny)));
      grid.cell_start.push_back(static_cast<std::uint32_t>(i));
      previous = k;
    }
  }
  grid.cell_start.push_back(static_cast<std::uint32_t>(n));
}

void candidate_pairs(const CellGrid& g, const ParticleStore& s, double extra, std::size_t cell_begin,
                     std::size_t cell_end, PairCandidateScan scan, std::vector<std::uint32_t>& out_a,
                     std::vector<std::uint32_t>& out_b, std::vector<double>& out_gap) {
  const std::int64_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const std::size_t ncell = g.cell_key.size();
  kernels::PairCandidateArgs args{s.pos_x.data(),
                                  s.pos_y.data(),
                                  s.pos_z.data(),
                                  s.radius.data(),
                                  s.id.data(),
                                  extra,
                                  0,
                                  0,
                                  0,
                                  0,
                                  false,
                                  nullptr,
                                  nullptr,
                                  0};
  std::size_t count = 0;
  auto emit = [&](std::uint32_t i_begin, std::uint32_t i_end, std::uint32_t j_begin, std::uint32_t j_end, bool same) {
    args.i_begin = i_begin;
    args.i_end = i_end;
    args.j_begin = j_begin;
    args.j_end = j_end;
    args.same_range = same;
    args.out_a = out_a.data();
    args.out_b = out_b.data();
    args.out_gap = out_gap.data();
    args.count = count;
    count = scan(args);
  };
  const std::size_t guess = 8 * static_cast<std::size_t>(g.cell_start[cell_end] - g.cell_start[cell_begin]) + 64;
  if (out_a.size() < guess) {
    out_a.resize(guess);
    out_b.resize(guess);
    out_gap.resize(guess);
  }
  auto room = [&](std::size_t more) {  // keeps `more` free entries past `count`
    if (count + more > out_a.size()) {
      out_a.resize(2 * (count + more));
      out_b.resize(2 * (count + more));
      out_gap.resize(2 * (count + more));
    }
  };
  // The half shell of a cell: the rest of its own x-row (dx = +1), the row dy = +1, and the three
  // rows dz = +1, dy = -1..1; each row is three consecutive keys (dx = -1..1). Cells are visited in
  // ascending key order, so each row's first key ascends too: one forward cursor per row.
  struct Row {
    std::int64_t dy, dz;
  };
  constexpr Row kRows[5] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  std::size_t cursor[5] = {cell_begin, cell_begin, cell_begin, cell_begin, cell_begin};
  for (std::size_t c = cell_begin; c < cell_end; ++c) {
    const std::int64_t ix = g.cell_x[c], iy = g.cell_y[c], iz = g.cell_z[c];
    const std::uint32_t begin = g.cell_start[c], end = g.cell_start[c + 1];
    room(static_cast<std::size_t>(end - begin) * (end - begin));
    emit(begin, end, begin, end, true);  // same cell: j > i
    for (int r = 0; r < 5; ++r) {
      const std::int64_t y = iy + kRows[r].dy, z = iz + kRows[r].dz;
      if (y < 0 || y >= ny || z >= nz) continue;
      const std::int64_t x_lo = r == 0 ? ix + 1 : std::max<std::int64_t>(ix - 1, 0);
      const std::int64_t x_hi = std::min<std::int64_t>(ix + 1, nx - 1);
      if (x_lo > x_hi) continue;
      const std::int64_t row_key = nx * (y + ny * z);
      const auto lo = static_cast<std::uint64_t>(row_key + x_lo), hi = static_cast<std::uint64_t>(row_key + x_hi);
      std::size_t k = cursor[r];
      while (k < ncell && g.cell_key[k] < lo) ++k;
      cursor[r] = k;
      std::size_t q_end = k;
      while (q_end < ncell && g.cell_key[q_end] <= hi) ++q_end;
      if (q_end == k) continue;
      // the cells of a row are consecutive in memory: one range of particles
      const std::uint32_t j_begin = g.cell_start[k], j_end = g.cell_start[q_end];
      room(static_cast<std::size_t>(end - begin) * (j_end - j_begin));
      emit(begin, end, j_begin, j_end, false);
    }
  }
  out_a.resize(count);
  out_b.resize(count);
  out_gap.resize(count);
}

}  // namespace dem::detail
