#include "neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dem::detail {

void configure_grid(CellGrid& grid, const double lo[3], const double hi[3], double cell_size) {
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

std::vector<std::uint32_t> sorted_order(const CellGrid& grid, const ParticleStore& s) {
  const std::size_t n = s.size();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);  // (cell key, id) -> unique
  std::vector<std::uint32_t> index_of_rank(n);
  for (std::size_t i = 0; i < n; ++i)
    keyed[i] = {cell_key_of(grid, s.pos_x[i], s.pos_y[i], s.pos_z[i]), static_cast<std::uint32_t>(i)};
  std::sort(keyed.begin(), keyed.end(), [&](const auto& l, const auto& r) {
    return l.first != r.first ? l.first < r.first : s.id[l.second] < s.id[r.second];
  });
  for (std::size_t i = 0; i < n; ++i) index_of_rank[i] = keyed[i].second;
  return index_of_rank;
}

void index_cells(CellGrid& grid, const ParticleStore& s) {
  grid.cell_key.clear();
  grid.cell_start.clear();
  const std::size_t n = s.size();
  std::uint64_t previous = ~std::uint64_t{0};
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t k = cell_key_of(grid, s.pos_x[i], s.pos_y[i], s.pos_z[i]);
    if (k != previous) {
      grid.cell_key.push_back(k);
      grid.cell_start.push_back(static_cast<std::uint32_t>(i));
      previous = k;
    }
  }
  grid.cell_start.push_back(static_cast<std::uint32_t>(n));
}

void candidate_pairs(const CellGrid& g, const ParticleStore& s, double extra,
                     std::vector<std::uint32_t>& out_a, std::vector<std::uint32_t>& out_b) {
  out_a.clear();
  out_b.clear();
  const std::int64_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const std::size_t ncell = g.cell_key.size();
  auto emit_pairs = [&](std::uint32_t i, std::uint32_t j_begin, std::uint32_t j_end) {
    const double xi = s.pos_x[i], yi = s.pos_y[i], zi = s.pos_z[i], ri = s.radius[i] + extra;
    for (std::uint32_t j = j_begin; j < j_end; ++j) {
      const double dx = s.pos_x[j] - xi, dy = s.pos_y[j] - yi, dz = s.pos_z[j] - zi;
      const double reach = ri + s.radius[j];
      if (dx * dx + dy * dy + dz * dz < reach * reach) {
        const bool i_first = s.id[i] < s.id[j];
        out_a.push_back(i_first ? i : j);
        out_b.push_back(i_first ? j : i);
      }
    }
  };
  for (std::size_t c = 0; c < ncell; ++c) {
    const std::uint64_t key = g.cell_key[c];
    const std::int64_t ix = static_cast<std::int64_t>(key) % nx;
    const std::int64_t iy = (static_cast<std::int64_t>(key) / nx) % ny;
    const std::int64_t iz = static_cast<std::int64_t>(key) / (nx * ny);
    const std::uint32_t begin = g.cell_start[c], end = g.cell_start[c + 1];
    // same cell: j > i
    for (std::uint32_t i = begin; i < end; ++i) emit_pairs(i, i + 1, end);
    // the 13 neighbour cells with a larger key (half shell)
    for (std::int64_t dz = 0; dz <= 1; ++dz) {
      if (iz + dz >= nz) continue;
      for (std::int64_t dy = (dz == 0 ? 0 : -1); dy <= 1; ++dy) {
        if (iy + dy < 0 || iy + dy >= ny) continue;
        for (std::int64_t dx = (dz == 0 && dy == 0 ? 1 : -1); dx <= 1; ++dx) {
          if (ix + dx < 0 || ix + dx >= nx) continue;
          const std::uint64_t nk = static_cast<std::uint64_t>((ix + dx) + nx * ((iy + dy) + ny * (iz + dz)));
          const auto it = std::lower_bound(g.cell_key.begin() + static_cast<std::ptrdiff_t>(c) + 1, g.cell_key.end(), nk);
          if (it == g.cell_key.end() || *it != nk) continue;
          const std::size_t nc = static_cast<std::size_t>(it - g.cell_key.begin());
          for (std::uint32_t i = begin; i < end; ++i) emit_pairs(i, g.cell_start[nc], g.cell_start[nc + 1]);
        }
      }
    }
  }
}

}  // namespace dem::detail
