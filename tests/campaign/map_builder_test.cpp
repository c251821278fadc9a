// Map builder with synthetic evaluators: grid order, threads, adaptive refinement,
// failure isolation, resume, statistics against hand counts.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <sstream>

#include "drft/common/error.hpp"
#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_stats.hpp"
#include "map_test_util.hpp"

namespace drft {
namespace {

std::vector<double> linspace(double a, double b, std::size_t n) {
  AxisSpec s{a, b, static_cast<long>(n)};
  return axis_values(s);
}

struct Collected {
  std::string csv;
  MapResult result;
};

Collected build(const MapGrid& grid, const EvaluatorFactory& factory, std::size_t threads, RefineOptions refine = {},
                const RowStore* resumed = nullptr, std::size_t chunk = 7) {
  ThreadRunner runner(factory, threads);
  std::ostringstream csv;
  MapSinks sinks;
  sinks.csv_row = [&](const MapCase& c, const MapRow& r) { write_csv_row(csv, c, 0.01, r); };
  MapBuildOptions opt;
  opt.refine = refine;
  opt.chunk = chunk;
  opt.resumed = resumed;
  Collected out;
  out.result = build_map(grid, opt, runner, sinks);
  out.csv = csv.str();
  return out;
}

TEST(MapBuilder, RowsComeInGridOrderWithEveryCellOnce) {
  const MapGrid grid({9.81, 1.62}, linspace(4, 24, 5), linspace(20, 70, 3));
  ThreadRunner runner(test::factory_of(test::layout_row), 3);
  std::vector<CellIndex> seen;
  MapSinks sinks;
  sinks.csv_row = [&](const MapCase& c, const MapRow&) { seen.push_back(c.cell); };
  MapBuildOptions opt;
  opt.chunk = 4;
  build_map(grid, opt, runner, sinks);
  ASSERT_EQ(seen.size(), 30u);
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], k);
  const MapCase c = grid.at(grid.index(1, 2, 3));
  EXPECT_EQ(c.gravity_index, 1u);
  EXPECT_EQ(c.angle_index, 2u);
  EXPECT_EQ(c.froude_index, 3u);
  EXPECT_DOUBLE_EQ(c.froude, 19.0);
  EXPECT_DOUBLE_EQ(c.angle_deg, 70.0);
}

TEST(MapBuilder, OutputDoesNotDependOnThreadCount) {
  const MapGrid grid({9.81, 1.62, 6.27e-5}, linspace(3.553, 24.87, 23), linspace(20, 70, 19));
  const Collected one = build(grid, test::factory_of(test::layout_row), 1);
  for (std::size_t threads : {2u, 5u}) {
    const Collected many = build(grid, test::factory_of(test::layout_row), threads);
    EXPECT_EQ(one.csv, many.csv) << threads << " threads";
  }
  RefineOptions adaptive{RefineMode::Adaptive, 4};
  EXPECT_EQ(build(grid, test::factory_of(test::layout_row), 1, adaptive).csv,
            build(grid, test::factory_of(test::layout_row), 4, adaptive).csv);
}

TEST(MapBuilder, AdaptiveMatchesFullWhileSolvingFewCells) {
  const MapGrid grid({9.81}, linspace(3.553, 24.87, 129), linspace(20, 70, 129));
  std::atomic<long> calls{0};
  auto counting = [&calls](const MapCase& c) {
    ++calls;
    return test::layout_row(c);
  };
  const Collected full = build(grid, test::factory_of(counting), 2);
  EXPECT_EQ(calls.load(), 129 * 129);
  calls = 0;
  const Collected adaptive = build(grid, test::factory_of(counting), 2, {RefineMode::Adaptive, 8});
  EXPECT_EQ(static_cast<std::uint64_t>(calls.load()), adaptive.result.impacts());
  std::size_t same = 0;
  for (std::size_t k = 0; k < full.result.codes.size(); ++k) same += full.result.codes[k] == adaptive.result.codes[k];
  const double agreement = static_cast<double>(same) / static_cast<double>(full.result.codes.size());
  const double solved = static_cast<double>(adaptive.result.impacts()) / static_cast<double>(grid.size());
  EXPECT_GE(agreement, 0.995);
  EXPECT_LE(solved, 0.15);  // 129^2 has relatively more boundary than the 257^2 acceptance grid
  EXPECT_EQ(adaptive.result.inferred + adaptive.result.impacts(), grid.size());
}

TEST(MapBuilder, AdaptiveOnUniformMapSolvesOnlyTheCoarseLattice) {
  const MapGrid grid({9.81}, linspace(1, 2, 17), linspace(20, 70, 9));
  const Collected r =
      build(grid, test::factory_of([](const MapCase&) { return test::ok_row(Outcome::FullStop); }), 2,
            {RefineMode::Adaptive, 8});
  EXPECT_EQ(r.result.impacts(), 3u * 2u);  // Fr lattice 0, 8, 16; angle lattice 0, 8
  EXPECT_EQ(r.result.inferred, 17u * 9u - 6u);
  for (CellCode c : r.result.codes) EXPECT_EQ(c, CellCode::FullStop);
}

TEST(MapBuilder, AdaptiveHandlesDegenerateAxes) {
  const MapGrid line({9.81}, linspace(1, 20, 33), {45.0});
  const Collected full = build(line, test::factory_of(test::layout_row), 1);
  const Collected adaptive = build(line, test::factory_of(test::layout_row), 1, {RefineMode::Adaptive, 16});
  EXPECT_EQ(full.result.codes, adaptive.result.codes);
  const MapGrid point({9.81}, {10.0}, {45.0});
  EXPECT_EQ(build(point, test::factory_of(test::layout_row), 1, {RefineMode::Adaptive, 8}).result.impacts(), 1u);
}

TEST(MapBuilder, AFailingCaseIsWrittenWithItsReasonAndTheMapGoesOn) {
  const MapGrid grid({9.81}, linspace(4, 24, 6), linspace(20, 70, 5));
  const CellIndex bad = grid.index(0, 2, 3);
  auto evaluator = [bad](const MapCase& c) {
    if (c.cell == bad) throw SolverError("CVODE flag -4, convergence failure");
    return test::layout_row(c);
  };
  const Collected r = build(grid, test::factory_of(evaluator), 2);
  EXPECT_EQ(r.result.failed, 1u);
  EXPECT_EQ(r.result.codes[bad], CellCode::Failed);
  EXPECT_NE(r.csv.find(",unresolved,,,,failed: CVODE flag -4; convergence failure,,,,\n"), std::string::npos) << r.csv;
  std::size_t lines = 0;
  for (char ch : r.csv) lines += ch == '\n';
  EXPECT_EQ(lines, 30u);
  // Adaptive refinement never spreads a failure into inferred cells.
  const Collected a = build(grid, test::factory_of(evaluator), 2, {RefineMode::Adaptive, 2});
  EXPECT_EQ(a.result.failed, 1u);
  EXPECT_EQ(a.result.codes[bad], CellCode::Failed);
}

TEST(MapBuilder, ResumedRowsAreReusedNotSolvedAgain) {
  const MapGrid grid({9.81, 1.62}, linspace(4, 24, 9), linspace(20, 70, 7));
  const Collected fresh = build(grid, test::factory_of(test::layout_row), 2);
  RowStore done;
  for (CellIndex c = 0; c < grid.size(); c += 3) done[c] = test::layout_row(grid.at(c));
  std::set<CellIndex> solved;
  std::mutex m;
  auto recording = [&](const MapCase& c) {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_TRUE(solved.insert(c.cell).second) << "solved twice";
    return test::layout_row(c);
  };
  const Collected resumed = build(grid, test::factory_of(recording), 2, {}, &done);
  EXPECT_EQ(resumed.csv, fresh.csv);
  EXPECT_EQ(resumed.result.from_checkpoint, done.size());
  EXPECT_EQ(solved.size() + done.size(), grid.size());
  for (const auto& kv : done) EXPECT_EQ(solved.count(kv.first), 0u);
}

// A 4 x 5 (angle x Fr) map at two gravities whose outcomes are given cell by cell.
//   angle 70 | F F F F F        F = full-stop, O = roll-out, R = ricochet
//   angle 50 | F F O O O
//   angle 30 | F O O R R
//   angle 10 | F O R R R        (row of the lowest angle)
//             Fr 2 4 6 8 10
TEST(MapStats, NumbersMatchAHandCountedGrid) {
  const char* rows[4] = {"FORRR", "FOORR", "FFOOO", "FFFFF"};  // angle index 0..3
  const MapGrid grid({9.81, 1.62}, linspace(2, 10, 5), linspace(10, 70, 4));
  auto evaluator = [&rows](const MapCase& c) {
    char ch = rows[c.angle_index][c.froude_index];
    if (c.gravity_index == 1 && c.angle_index == 3 && c.froude_index == 4) ch = 'O';  // one cell differs
    return test::ok_row(ch == 'F' ? Outcome::FullStop : ch == 'O' ? Outcome::RollOut : Outcome::Ricochet);
  };
  const Collected r = build(grid, test::factory_of(evaluator), 2);
  const MapStats s = compute_map_stats(grid, r.result.codes);
  const GravityStats& e = s.gravities[0];
  EXPECT_EQ(e.counts[0], 5u);  // ricochet
  EXPECT_EQ(e.counts[1], 6u);  // roll-out
  EXPECT_EQ(e.counts[2], 9u);  // full-stop
  EXPECT_DOUBLE_EQ(e.fractions[1], 6.0 / 20.0);
  EXPECT_DOUBLE_EQ(e.roll_out_to_ricochet, 6.0 / 5.0);
  EXPECT_DOUBLE_EQ(e.roll_out_share, 6.0 / 11.0);
  ASSERT_TRUE(e.full_stop_end_at_min_angle.has_value());
  EXPECT_DOUBLE_EQ(e.full_stop_end_at_min_angle->at, 3.0);  // between Fr 2 and 4
  EXPECT_EQ(e.full_stop_end_at_min_angle->to, CellCode::RollOut);
  ASSERT_TRUE(e.ricochet_end_at_max_froude.has_value());
  EXPECT_DOUBLE_EQ(e.ricochet_end_at_max_froude->at, 40.0);  // between 30 and 50 deg
  EXPECT_EQ(e.ricochet_end_at_max_froude->to, CellCode::RollOut);
  EXPECT_EQ(e.along_min_angle.size(), 2u);  // F->O at 3, O->R at 5
  EXPECT_DOUBLE_EQ(e.along_min_angle[1].at, 5.0);
  ASSERT_TRUE(e.centroids[0].has_value());
  EXPECT_DOUBLE_EQ(e.centroids[0]->froude, (6 + 8 + 10 + 8 + 10) / 5.0);
  EXPECT_DOUBLE_EQ(e.centroids[0]->angle_deg, (10 * 3 + 30 * 2) / 5.0);
  EXPECT_EQ(s.gravities[1].counts[1], 7u);
  EXPECT_DOUBLE_EQ(s.agreement_all, 19.0 / 20.0);
  EXPECT_DOUBLE_EQ(s.agreement[0][1], 19.0 / 20.0);
  const nlohmann::json j = map_stats_to_json(s, {"earth", "moon"});
  EXPECT_DOUBLE_EQ(j["gravities"][0]["roll_out_to_ricochet_area_ratio"].get<double>(), 1.2);
  EXPECT_EQ(j["gravities"][1]["label"], "moon");
}

TEST(MapStats, EdgesWithoutTheTransitionGiveNoIntercept) {
  const MapGrid grid({9.81}, linspace(2, 10, 3), linspace(10, 70, 3));
  const Collected r = build(grid, test::factory_of([](const MapCase&) { return test::ok_row(Outcome::RollOut); }), 1);
  const MapStats s = compute_map_stats(grid, r.result.codes);
  EXPECT_FALSE(s.gravities[0].full_stop_end_at_min_angle.has_value());
  EXPECT_FALSE(s.gravities[0].ricochet_end_at_max_froude.has_value());
  EXPECT_TRUE(std::isnan(s.gravities[0].roll_out_to_ricochet));
  EXPECT_TRUE(map_stats_to_json(s, {})["gravities"][0]["roll_out_to_ricochet_area_ratio"].is_null());
}

}  // namespace
}  // namespace drft
