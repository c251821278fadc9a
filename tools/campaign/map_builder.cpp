#include "drft/campaign/map_builder.hpp"

#include <algorithm>
#include <chrono>

#include "map_refine.hpp"

namespace drft {

std::string to_string(RefineMode m) { return m == RefineMode::Full ? "full" : "adaptive"; }
namespace {

// Tallies of one finished or inferred row.
void tally(MapResult& result, CellIndex cell, const MapRow& row) {
  result.codes[cell] = cell_code(row);
  if (row.status == RowStatus::Failed) ++result.failed;
  if (row.status == RowStatus::Unresolved) ++result.unresolved;
  if (row.status == RowStatus::Inferred) ++result.inferred;
}

// Rows for `cells`: taken from the checkpoint when there, solved otherwise.
std::vector<MapRow> solve_cells(const MapGrid& grid, const std::vector<CellIndex>& cells, const MapBuildOptions& opt,
                                CaseRunner& runner, const MapSinks& sinks, const std::string& label,
                                MapResult& result) {
  std::vector<MapRow> rows(cells.size());
  std::vector<MapCase> todo;
  std::vector<std::size_t> slot;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (opt.resumed != nullptr) {
      const auto it = opt.resumed->find(cells[k]);
      if (it != opt.resumed->end()) {
        rows[k] = it->second;
        ++result.from_checkpoint;
        continue;
      }
    }
    todo.push_back(grid.at(cells[k]));
    slot.push_back(k);
  }
  if (todo.empty()) return rows;
  if (sinks.batch_started && !label.empty()) sinks.batch_started(label, todo.size());
  std::vector<MapRow> fresh = runner.run(todo, sinks.finished);
  for (std::size_t k = 0; k < todo.size(); ++k) {
    result.solve_seconds += fresh[k].wall_seconds;
    rows[slot[k]] = std::move(fresh[k]);
  }
  result.solved_this_run += todo.size();
  return rows;
}

std::size_t remaining_to_solve(const MapGrid& grid, const MapBuildOptions& opt) {
  const std::size_t all = static_cast<std::size_t>(grid.size());
  if (opt.resumed == nullptr) return all;
  std::size_t done = 0;
  for (const auto& kv : *opt.resumed) done += kv.first < grid.size() ? 1 : 0;
  return all - std::min(all, done);
}

void build_full(const MapGrid& grid, const MapBuildOptions& opt, CaseRunner& runner, const MapSinks& sinks,
                MapResult& result) {
  if (sinks.batch_started) sinks.batch_started("map", remaining_to_solve(grid, opt));
  const CellIndex n = grid.size();
  const CellIndex chunk = std::max<CellIndex>(1, opt.chunk);
  std::vector<CellIndex> cells;
  for (CellIndex start = 0; start < n; start += chunk) {
    const CellIndex stop = std::min(n, start + chunk);
    cells.clear();
    for (CellIndex c = start; c < stop; ++c) cells.push_back(c);
    const std::vector<MapRow> rows = solve_cells(grid, cells, opt, runner, sinks, "", result);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      tally(result, cells[k], rows[k]);
      if (sinks.csv_row) sinks.csv_row(grid.at(cells[k]), rows[k]);
    }
  }
  result.levels = 1;
}

// A cell refinement did not solve: inferred from equal corners, or unresolved when refinement
// never reached it (it stopped advancing).
MapRow unsolved_row(CellCode code, bool stalled) {
  if (code != CellCode::Unknown) return inferred_row(outcome_of(code));
  MapRow row;
  row.outcome = Outcome::Unresolved;
  row.status = RowStatus::Unresolved;
  row.reason = stalled ? "refinement: the cell queue stopped advancing" : "refinement: cell never reached";
  return row;
}

void build_adaptive(const MapGrid& grid, const MapBuildOptions& opt, CaseRunner& runner, const MapSinks& sinks,
                    MapResult& result) {
  detail::Refinement refine(grid, opt.refine.coarse_step);
  RowStore solved;
  std::vector<CellIndex> need = refine.initial_points();
  bool stalled = false;
  while (!need.empty()) {
    if (!detail::queue_advances(need, solved)) {  // a level asking again for solved cells would never end
      stalled = true;
      break;
    }
    ++result.levels;
    const std::vector<MapRow> rows =
        solve_cells(grid, need, opt, runner, sinks, "level " + std::to_string(result.levels), result);
    for (std::size_t k = 0; k < need.size(); ++k) {
      refine.set_solved(need[k], cell_code(rows[k]));
      solved[need[k]] = rows[k];
    }
    need = refine.next_points();
  }
  for (CellIndex c = 0; c < grid.size(); ++c) {
    const auto it = solved.find(c);
    const MapRow row = it != solved.end() ? it->second : unsolved_row(refine.code(c), stalled);
    tally(result, c, row);
    if (sinks.csv_row) sinks.csv_row(grid.at(c), row);
  }
}

}  // namespace

MapResult build_map(const MapGrid& grid, const MapBuildOptions& options, CaseRunner& runner, const MapSinks& sinks) {
  const auto t0 = std::chrono::steady_clock::now();
  MapResult result;
  result.codes.assign(static_cast<std::size_t>(grid.size()), CellCode::Unknown);
  if (options.refine.mode == RefineMode::Full) {
    build_full(grid, options, runner, sinks, result);
  } else {
    build_adaptive(grid, options, runner, sinks, result);
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace drft
