#include "drft/solver/map_grid.hpp"

namespace drft {

MapGrid::MapGrid(const MapSpec& spec)
    : MapGrid(spec.gravities_mps2, axis_values(spec.froude), axis_values(spec.angle_deg)) {}

MapGrid::MapGrid(std::vector<double> gravities, std::vector<double> froude, std::vector<double> angle_deg)
    : gravities_(std::move(gravities)), froude_(std::move(froude)), angle_(std::move(angle_deg)) {}

MapCase MapGrid::at(CellIndex cell) const {
  MapCase c;
  c.cell = cell;
  const CellIndex per_g = cells_per_gravity();
  c.gravity_index = static_cast<std::size_t>(cell / per_g);
  const CellIndex rest = cell % per_g;
  c.angle_index = static_cast<std::size_t>(rest / n_froude());
  c.froude_index = static_cast<std::size_t>(rest % n_froude());
  c.gravity_mps2 = gravities_[c.gravity_index];
  c.froude = froude_[c.froude_index];
  c.angle_deg = angle_[c.angle_index];
  return c;
}

}  // namespace drft
