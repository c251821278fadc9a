#include "map_refine.hpp"

#include <algorithm>

namespace drft::detail {
namespace {
std::vector<std::uint32_t> lattice(std::size_t n, long step) {
  std::vector<std::uint32_t> v;
  const std::size_t s = static_cast<std::size_t>(step);
  for (std::size_t k = 0; k + 1 < n; k += s) v.push_back(static_cast<std::uint32_t>(k));
  v.push_back(static_cast<std::uint32_t>(n - 1));
  return v;
}

bool is_physical(CellCode c) {
  return c == CellCode::Ricochet || c == CellCode::RollOut || c == CellCode::FullStop;
}
}  // namespace

bool queue_advances(const std::vector<CellIndex>& need, const RowStore& solved) {
  for (CellIndex c : need) {
    if (solved.count(c) != 0) return false;
  }
  return true;
}

Refinement::Refinement(const MapGrid& grid, long coarse_step)
    : grid_(grid),
      codes_(static_cast<std::size_t>(grid.size()), CellCode::Unknown),
      state_(static_cast<std::size_t>(grid.size()), kUnknown),
      lattice_i_(lattice(grid.n_froude(), coarse_step)),
      lattice_j_(lattice(grid.n_angle(), coarse_step)) {}

std::vector<CellIndex> Refinement::initial_points() {
  std::vector<CellIndex> need;
  const std::size_t ni = lattice_i_.size(), nj = lattice_j_.size();
  for (std::uint32_t g = 0; g < grid_.n_gravity(); ++g) {
    for (std::size_t b = 0; b < nj; ++b) {
      for (std::size_t a = 0; a < ni; ++a) request(at(g, lattice_i_[a], lattice_j_[b]), need);
    }
    for (std::size_t b = 0; b < std::max<std::size_t>(1, nj - 1); ++b) {
      for (std::size_t a = 0; a < std::max<std::size_t>(1, ni - 1); ++a) {
        rects_.push_back({g, lattice_i_[a], lattice_i_[std::min(a + 1, ni - 1)], lattice_j_[b],
                          lattice_j_[std::min(b + 1, nj - 1)]});
      }
    }
  }
  std::sort(need.begin(), need.end());
  return need;
}

void Refinement::set_solved(CellIndex cell, CellCode code) {
  codes_[cell] = code;
  state_[cell] = kSolved;
}

void Refinement::request(CellIndex cell, std::vector<CellIndex>& need) {
  if (state_[cell] == kSolved || state_[cell] == kPending) return;
  state_[cell] = kPending;
  need.push_back(cell);
}

bool Refinement::uniform(const Rect& r, CellCode& code) const {
  code = codes_[at(r.g, r.i0, r.j0)];
  if (!is_physical(code)) return false;
  return codes_[at(r.g, r.i1, r.j0)] == code && codes_[at(r.g, r.i0, r.j1)] == code &&
         codes_[at(r.g, r.i1, r.j1)] == code;
}

void Refinement::fill(const Rect& r, CellCode code) {
  for (std::uint32_t j = r.j0; j <= r.j1; ++j) {
    for (std::uint32_t i = r.i0; i <= r.i1; ++i) {
      const CellIndex c = at(r.g, i, j);
      if (state_[c] == kSolved || state_[c] == kPending) continue;
      codes_[c] = code;
      state_[c] = kInferred;
    }
  }
}

void Refinement::split(const Rect& r, std::vector<Rect>& out, std::vector<CellIndex>& need) {
  std::uint32_t is[3] = {r.i0, r.i1, r.i1};
  std::uint32_t js[3] = {r.j0, r.j1, r.j1};
  int ni = 1, nj = 1;
  if (r.i1 - r.i0 > 1) is[1] = r.i0 + (r.i1 - r.i0) / 2, ni = 2;
  if (r.j1 - r.j0 > 1) js[1] = r.j0 + (r.j1 - r.j0) / 2, nj = 2;
  for (int b = 0; b < nj; ++b) {
    for (int a = 0; a < ni; ++a) {
      const Rect s{r.g, is[a], is[a + 1], js[b], js[b + 1]};
      request(at(s.g, s.i0, s.j0), need);
      request(at(s.g, s.i1, s.j0), need);
      request(at(s.g, s.i0, s.j1), need);
      request(at(s.g, s.i1, s.j1), need);
      out.push_back(s);
    }
  }
}

std::vector<CellIndex> Refinement::next_points() {
  std::vector<CellIndex> need;
  while (need.empty() && !rects_.empty()) {
    std::vector<Rect> next;
    for (const Rect& r : rects_) {
      CellCode code;
      if (uniform(r, code)) {
        fill(r, code);
      } else if (r.i1 - r.i0 > 1 || r.j1 - r.j0 > 1) {
        split(r, next, need);
      }
    }
    rects_.swap(next);
  }
  std::sort(need.begin(), need.end());
  return need;
}

}  // namespace drft::detail
