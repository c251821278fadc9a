// Uniform cell grid over the grains' bounding box, filled by a counting sort
// (two passes, no per-cell containers). Within a cell, ids are ascending.
// Buffers are kept between builds, so a rebuild allocates nothing once the
// sizes have settled.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace drft::dem {

struct CellGrid {
  double x0 = 0.0, z0 = 0.0, cell = 1.0;
  int nx = 0, nz = 0;
  std::vector<int> cell_start;  // size nx*nz+1
  std::vector<int> cell_items;  // particle ids, grouped by cell
  std::vector<int> cell_of;     // cell of each particle

  // Cells of at least min_cell; larger when the box would need more than
  // max_cells_per_item cells per item (ejecta far from the bed).
  void build(const std::vector<double>& x, const std::vector<double>& z, double min_cell,
             std::size_t max_cells_per_item);
  int col(double x) const { return std::min(nx - 1, static_cast<int>((x - x0) / cell)); }
  int row(double z) const { return std::min(nz - 1, static_cast<int>((z - z0) / cell)); }

 private:
  std::vector<int> fill_;
};

}  // namespace drft::dem
