#include "drft/dem/cell_grid.hpp"

namespace drft::dem {

void CellGrid::build(const std::vector<double>& x, const std::vector<double>& z, double min_cell,
                     std::size_t max_cells_per_item) {
  const std::size_t n = x.size();
  double xmin = 0.0, xmax = 0.0, zmin = 0.0, zmax = 0.0;
  if (n > 0) {
    const auto [xlo, xhi] = std::minmax_element(x.begin(), x.end());
    const auto [zlo, zhi] = std::minmax_element(z.begin(), z.end());
    xmin = *xlo; xmax = *xhi; zmin = *zlo; zmax = *zhi;
  }
  const std::size_t cap = max_cells_per_item * n + 64;
  double c = min_cell;
  while (true) {
    nx = static_cast<int>((xmax - xmin) / c) + 1;
    nz = static_cast<int>((zmax - zmin) / c) + 1;
    if (static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz) <= cap) break;
    c *= 1.5;  // larger cells stay correct (the stencil still covers the cutoff)
  }
  x0 = xmin;
  z0 = zmin;
  cell = c;
  const std::size_t ncell = static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz);
  cell_of.resize(n);
  cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = row(z[i]) * nx + col(x[i]);
    ++cell_start[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  for (std::size_t k = 0; k < ncell; ++k) cell_start[k + 1] += cell_start[k];
  cell_items.resize(n);
  fill_.assign(cell_start.begin(), cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    cell_items[static_cast<std::size_t>(fill_[static_cast<std::size_t>(cell_of[i])]++)] = static_cast<int>(i);
  }
}

}  // namespace drft::dem
