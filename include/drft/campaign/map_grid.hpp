// The cells of a behaviour map and their order. Case index =
// ((gravity * n_angle + angle) * n_froude + froude) * repeats + repeat: gravity-major, then
// angle, then Fr, then the repeat (a DEM map's impactor positions; 1 repeat for the DRFT, where
// the index is the cell's), which is the row order of map.csv.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>


namespace drft {

// Evenly spaced values min..max (count >= 1; count 1 gives {min}).
struct AxisSpec {
  double min = 0;
  double max = 0;
  long count = 1;
};
std::vector<double> axis_values(const AxisSpec& axis);

using CellIndex = std::uint64_t;

// One case of the map: where it is and what to solve.
struct MapCase {
  CellIndex cell = 0;
  std::size_t gravity_index = 0;
  std::size_t angle_index = 0;
  std::size_t froude_index = 0;
  std::size_t repeat = 0;
  double gravity_mps2 = 0;
  double froude = 0;
  double angle_deg = 0;
};

class MapGrid {
 public:
  MapGrid(std::vector<double> gravities, std::vector<double> froude, std::vector<double> angle_deg,
          std::size_t repeats = 1);

  std::size_t n_gravity() const { return gravities_.size(); }
  std::size_t n_angle() const { return angle_.size(); }
  std::size_t n_froude() const { return froude_.size(); }
  std::size_t repeats() const { return repeats_; }
  std::size_t cells_per_gravity() const { return n_angle() * n_froude(); }
  // Cases (cells x repeats).
  CellIndex size() const { return static_cast<CellIndex>(n_gravity()) * cells_per_gravity() * repeats_; }

  CellIndex index(std::size_t g, std::size_t angle, std::size_t fr, std::size_t repeat = 0) const {
    return ((static_cast<CellIndex>(g) * n_angle() + angle) * n_froude() + fr) * repeats_ + repeat;
  }
  MapCase at(CellIndex cell) const;

  const std::vector<double>& gravities() const { return gravities_; }
  const std::vector<double>& froude() const { return froude_; }
  const std::vector<double>& angle_deg() const { return angle_; }

 private:
  std::vector<double> gravities_;
  std::vector<double> froude_;
  std::vector<double> angle_;
  std::size_t repeats_ = 1;
};

}  // namespace drft
