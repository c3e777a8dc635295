// Uniform cell grid over the domain box. Particles are sorted by (cell, id); only occupied cells
// are stored (a sorted key list), so a mostly empty vessel costs nothing per empty cell.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "pass_args.hpp"
#include "particle_store.hpp"

namespace dem::detail {

struct CellGrid {
  double origin[3] = {0, 0, 0};
  double cell_size = 1.0;  ///< >= the largest candidate distance [m]
  std::int64_t dims[3] = {1, 1, 1};
  std::vector<std::uint64_t> cell_key;               ///< occupied cells, ascending
  std::vector<std::uint32_t> cell_start;             ///< first particle of each occupied cell; size + 1
  std::vector<std::int32_t> cell_x, cell_y, cell_z;  ///< integer coordinates of each occupied cell
};

/// Sets the grid for the domain box and the given cell size.
void configure_grid(CellGrid& grid, const double lo[3], const double hi[3], double cell_size);

/// Cell key of a point (clamped into the grid).
std::uint64_t cell_key_of(const CellGrid& grid, double x, double y, double z);

/// Runs f(block, begin, end) over the fixed blocks [k block, (k + 1) block) of [0, n), possibly in
/// parallel (the world's pool); a result must not depend on which blocks run together.
using BlockFn = std::function<void(std::size_t, std::size_t, std::size_t)>;
using BlockRunner = std::function<void(std::size_t n, std::size_t block, const BlockFn& f)>;

/// Each particle's cell key, in memory order (key.size() = store.size()).
void cell_keys(const CellGrid& grid, const ParticleStore& store, std::vector<std::uint64_t>& key,
               const BlockRunner& run);

/// Memory order sorted by (cell key, id): returns the permutation (new position -> old index).
/// `index_of_id` maps stable ids to current memory indices (-1 for ids not in the store). A stable
/// LSD radix sort whose passes count and scatter by fixed blocks: the same permutation for any
/// thread count, and the same as one serial pass.
std::vector<std::uint32_t> sorted_order(const std::vector<std::uint64_t>& key,
                                        const std::vector<std::int64_t>& index_of_id, const BlockRunner& run);

/// Fills the occupied-cell list from the keys of a store already sorted by sorted_order()
/// (sorted_key[i] = the key of the particle now at i).
void index_cells(CellGrid& grid, const std::vector<std::uint64_t>& sorted_key);

/// Candidate pairs with centre distance < r_a + r_b + extra whose first particle lies in the
/// occupied cells [cell_begin, cell_end); a has the lower stable id. Blocks of cells are
/// independent, so they may run in parallel and be concatenated in block order. `scan` is the
/// kernel path's pass over a cell against a row of cells (every path gives the same list). `gap`:
/// each candidate's centre distance - r_a - r_b [m].
using PairCandidateScan = std::size_t (*)(const kernels::PairCandidateArgs&);
void candidate_pairs(const CellGrid& grid, const ParticleStore& store, double extra, std::size_t cell_begin,
                     std::size_t cell_end, PairCandidateScan scan, std::vector<std::uint32_t>& a,
                     std::vector<std::uint32_t>& b, std::vector<double>& gap);

}  // namespace dem::detail
