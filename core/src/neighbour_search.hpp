// Uniform cell grid over the domain box. Particles are sorted by (cell, id); only occupied cells
// are stored (a sorted key list), so a mostly empty vessel costs nothing per empty cell.
#pragma once
#include <cstdint>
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

/// Memory order sorted by (cell key, id): returns the permutation (new position -> old index).
/// `index_of_id` maps stable ids to current memory indices (-1 for ids not in the store).
std::vector<std::uint32_t> sorted_order(const CellGrid& grid, const ParticleStore& store,
                                        const std::vector<std::int64_t>& index_of_id);

/// Fills the occupied-cell list of a store already sorted by sorted_order().
void index_cells(CellGrid& grid, const ParticleStore& store);

/// Candidate pairs with centre distance < r_a + r_b + extra whose first particle lies in the
/// occupied cells [cell_begin, cell_end); a has the lower stable id. Blocks of cells are
/// independent, so they may run in parallel and be concatenated in block order. `scan` is the
/// kernel path's pass over a cell against a row of cells (every path gives the same list).
using PairCandidateScan = std::size_t (*)(const kernels::PairCandidateArgs&);
void candidate_pairs(const CellGrid& grid, const ParticleStore& store, double extra, std::size_t cell_begin,
                     std::size_t cell_end, PairCandidateScan scan, std::vector<std::uint32_t>& a,
                     std::vector<std::uint32_t>& b);

}  // namespace dem::detail
