// Adaptive refinement bookkeeping (private to the map builder): which grid points
// to solve next, and the outcome each cell takes.
#pragma once

#include <cstdint>
#include <vector>

#include "drft/campaign/map_grid.hpp"
#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_row.hpp"

namespace drft::detail {

// False when a refinement level asks for a cell already solved: the queue no longer advances.
bool queue_advances(const std::vector<CellIndex>& need, const RowStore& solved);

class Refinement {
 public:
  Refinement(const MapGrid& grid, long coarse_step);

  // The coarse lattice of every gravity panel (always includes the last index of each axis).
  std::vector<CellIndex> initial_points();
  void set_solved(CellIndex cell, CellCode code);
  // Fill uniform rectangles, split the others; the points their corners still need
  // (sorted, each once). Empty when the map is complete.
  std::vector<CellIndex> next_points();
  CellCode code(CellIndex cell) const { return codes_[cell]; }

 private:
  struct Rect {
    std::uint32_t g, i0, i1, j0, j1;  // gravity; Fr index range [i0, i1]; angle index range [j0, j1]
  };
  enum State : std::uint8_t { kUnknown = 0, kInferred = 1, kSolved = 2, kPending = 3 };

  CellIndex at(std::uint32_t g, std::uint32_t i, std::uint32_t j) const { return grid_.index(g, j, i); }
  bool uniform(const Rect& r, CellCode& code) const;
  void fill(const Rect& r, CellCode code);
  void split(const Rect& r, std::vector<Rect>& out, std::vector<CellIndex>& need);
  void request(CellIndex cell, std::vector<CellIndex>& need);

  const MapGrid& grid_;
  std::vector<Rect> rects_;
  std::vector<CellCode> codes_;
  std::vector<std::uint8_t> state_;
  std::vector<std::uint32_t> lattice_i_, lattice_j_;
};

}  // namespace drft::detail
