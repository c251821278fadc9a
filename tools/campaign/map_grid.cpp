#include "drft/campaign/map_grid.hpp"

namespace drft {

std::vector<double> axis_values(const AxisSpec& axis) {
  std::vector<double> v(static_cast<std::size_t>(axis.count));
  if (axis.count == 1) {
    v[0] = axis.min;
    return v;
  }
  const double span = axis.max - axis.min;
  const double n = static_cast<double>(axis.count - 1);
  for (long k = 0; k < axis.count; ++k) v[static_cast<std::size_t>(k)] = axis.min + span * (static_cast<double>(k) / n);
  v.back() = axis.max;
  return v;
}

MapGrid::MapGrid(std::vector<double> gravities, std::vector<double> froude, std::vector<double> angle_deg,
                 std::size_t repeats)
    : gravities_(std::move(gravities)), froude_(std::move(froude)), angle_(std::move(angle_deg)),
      repeats_(repeats == 0 ? 1 : repeats) {}

MapCase MapGrid::at(CellIndex index) const {
  MapCase c;
  c.cell = index;
  c.repeat = static_cast<std::size_t>(index % repeats_);
  const CellIndex cell = index / repeats_;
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
