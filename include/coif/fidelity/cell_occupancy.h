#pragma once
// Which cubic cells a strand set passes through, and the strands' line direction in each: the 3D
// half of the fidelity metrics (occupancy IoU, per-cell direction error).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"

namespace coif::fidelity {

/// Occupied cells, sorted by key, each with its structure tensor.
struct CellOccupancy {
  double cell = 1.0;  ///< cm, cell edge; cell (i, j, k) is [i, i+1) x [j, j+1) x [k, k+1) times cell
  /// #cells keys, strictly increasing: pack_cell(i, j, k).
  std::vector<std::uint64_t> keys;
  /// #cells symmetric tensors sum(len * d d^T) as (xx, yy, zz, xy, xz, yz), d the unit direction
  /// of the segment a sample lies on and len the segment length the sample stands for.
  std::vector<std::array<float, 6>> tensor;

  std::size_t size() const { return keys.size(); }
};

/// Cells reachable by pack_cell: |i|, |j|, |k| < 2^20.
inline constexpr std::int64_t kMaxCellIndex = (std::int64_t(1) << 20) - 1;

/// Packs cell coordinates (each within +-kMaxCellIndex) into one key whose order is (i, j, k)
/// lexicographic.
inline std::uint64_t pack_cell(std::int64_t i, std::int64_t j, std::int64_t k) {
  const auto u = [](std::int64_t v) { return std::uint64_t(v + kMaxCellIndex + 1); };
  return (u(i) << 42) | (u(j) << 21) | u(k);
}
std::array<std::int64_t, 3> unpack_cell(std::uint64_t key);

/// Samples every segment at k+1 evenly spaced points (both ends), k = ceil(length / (cell/4)),
/// and marks the cell of each. `strands` must have consistent offsets and positions. Bad input when cell is not positive and
/// finite, or a point lies farther than kMaxCellIndex cells from the origin (name `what`).
/// Cells are merged through a dense array when the strands' box holds at most max_dense_cells
/// cells, else by sorting; both give the same result, bit for bit, for any thread count.
Result<CellOccupancy> occupy(const Strands& strands, double cell, const std::string& what,
                             std::int64_t max_dense_cells = std::int64_t(1) << 24);

/// Unit principal eigenvector (largest eigenvalue) of a tensor as stored in CellOccupancy, by
/// Jacobi rotations; (1, 0, 0) for the zero tensor.
glm::dvec3 principal_axis(const std::array<float, 6>& t);

}  // namespace coif::fidelity
