// drft compare REFERENCE_MAP_DIR PREDICTION_MAP_DIR -o DIR: two behaviour maps cell by cell (a DEM
// map against the DRFT map on its grid, docs/validation.md): compare.json and compare.png
// (reference | prediction | disagreeing cells, one row of panels per gravity).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "drft/campaign/map_compare.hpp"
#include "drft/campaign/map_grid.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/metadata.hpp"
#include "map_csv_read.hpp"
#include "map_render.hpp"

namespace drft::cli {

namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::string reference, prediction, out_dir = "out/compare";
  bool quiet = false, pictures = true;
};

CellCode code_of(char c) { return c >= '0' && c <= '5' ? static_cast<CellCode>(c - '0') : CellCode::Unknown; }

std::vector<CompareCell> read_cells(const std::string& dir) {
  if (!fs::is_directory(dir)) throw ConfigError(dir, dir + ": not a directory (give map output directories)");
  std::vector<CompareCell> cases;
  for (const CsvCase& c : read_map_csv((fs::path(dir) / "map.csv").string())) {
    cases.push_back({c.gravity, c.froude, c.angle, code_of(c.code), c.depth, c.exit_froude, c.exit_angle});
  }
  return cells_from_cases(cases);
}

// The distinct values of a field, sorted or in order of first appearance.
std::vector<double> distinct(const std::vector<CompareCell>& cells, double CompareCell::*field, bool sorted = true) {
  std::vector<double> v;
  for (const CompareCell& c : cells) {
    const double x = c.*field;
    bool seen = false;
    for (double y : v) seen = seen || same_axis_value(x, y);
    if (!seen) v.push_back(x);
  }
  if (sorted) std::sort(v.begin(), v.end());
  return v;
}

std::size_t index_of(const std::vector<double>& v, double x) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (std::fabs(v[k] - x) < std::fabs(v[best] - x)) best = k;
  }
  return best;
}

// Three panels per gravity: reference, prediction, and the prediction where the two decided
// differently (blank where they agree; the reference's mixed / unresolved cells as such).
void write_compare_png(const std::string& path, const MapComparison& m, const std::string& ref_name,
                       const std::string& pred_name) {
  const std::vector<double> gs = distinct(m.reference, &CompareCell::gravity_mps2, false);
  const std::vector<double> fr = distinct(m.reference, &CompareCell::froude);
  const std::vector<double> an = distinct(m.reference, &CompareCell::angle_deg);
  std::vector<double> panels;
  for (double g : gs) panels.insert(panels.end(), {g, g, g});
  const MapGrid grid(panels, fr, an);
  std::vector<CellCode> codes(static_cast<std::size_t>(grid.size()), CellCode::Unknown);
  for (std::size_t k = 0; k < m.reference.size(); ++k) {
    const CompareCell &a = m.reference[k], &b = m.prediction[k];
    const std::size_t g = 3 * index_of(gs, a.gravity_mps2), ai = index_of(an, a.angle_deg), fi = index_of(fr, a.froude);
    codes[grid.index(g, ai, fi)] = a.code;
    codes[grid.index(g + 1, ai, fi)] = b.code;
    const bool decided_a = a.code <= CellCode::FullStop, decided_b = b.code <= CellCode::FullStop;
    codes[grid.index(g + 2, ai, fi)] = !decided_a ? a.code : (!decided_b ? b.code : (a.code != b.code ? b.code : CellCode::Unknown));
  }
  MapPicture pic{&grid, &codes, {}, "Cell by cell: " + ref_name + " | " + pred_name + " | disagreeing cells"};
  for (double g : gs) {
    char t[64];
    std::snprintf(t, sizeof t, "g = %.4g m/s^2", g);
    pic.panel_titles.push_back(ref_name + ", " + t);
    pic.panel_titles.push_back(pred_name + ", " + t);
    pic.panel_titles.push_back("disagreeing: " + pred_name + "'s outcome (light grey: agree)");
  }
  write_map_png(path, pic);
}

void print_summary(const nlohmann::json& s) {
  const auto& a = s["all"];
  std::printf("compare: %llu cells matched, %llu decided in both, agreement %.1f %%",
              a["cells"].get<unsigned long long>(), a["decided_in_both"].get<unsigned long long>(),
              100.0 * a["agreement"].get<double>());
  const auto& d = a["max_depth_ratio"];
  if (!d["median"].is_null()) std::printf("; max depth ratio median %.3f", d["median"].get<double>());
  std::printf("\n");
  for (const auto& g : s["gravities"]) {
    std::printf("  g = %-8.4g agreement %5.1f %% (%llu of %llu decided cells)\n", g["gravity_mps2"].get<double>(),
                100.0 * g["agreement"].get<double>(), g["agreeing"].get<unsigned long long>(),
                g["decided_in_both"].get<unsigned long long>());
  }
}

int run_compare(const CompareOptions& o) {
  const std::vector<CompareCell> ref = read_cells(o.reference), pred = read_cells(o.prediction);
  const MapComparison m = compare_maps(ref, pred);
  ensure_directory(o.out_dir);
  nlohmann::json out = m.summary;
  out["reference"] = o.reference;
  out["prediction"] = o.prediction;
  out["metadata"] = run_metadata();
  write_file_atomic((fs::path(o.out_dir) / "compare.json").string(), out.dump(2) + "\n");
  if (o.pictures) {
    write_compare_png((fs::path(o.out_dir) / "compare.png").string(), m, fs::path(o.reference).filename().string(),
                      fs::path(o.prediction).filename().string());
  }
  if (!o.quiet) {
    print_summary(m.summary);
    std::printf("  wrote %s/compare.json%s\n", o.out_dir.c_str(), o.pictures ? ", compare.png" : "");
  }
  return kExitOk;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Two behaviour maps cell by cell (a DEM map and the DRFT map on its grid): agreement, confusion, "
                 "depth and exit ratios; compare.json, compare.png");
  cmd->add_option("REFERENCE_DIR", opts->reference, "Map directory of the reference (a drft dem map output)")->required();
  cmd->add_option("PREDICTION_DIR", opts->prediction, "Map directory of the prediction (a drft map output on the same grid)")
      ->required();
  cmd->add_option("-o,--out", opts->out_dir, "Output directory (created if absent)")->capture_default_str();
  cmd->add_flag("-q,--quiet", opts->quiet, "No summary on stdout");
  cmd->add_flag("!--no-pictures", opts->pictures, "Skip compare.png");
  cmd->footer(
      "Example (the DRFT against the shipped DEM map, on its grid):\n"
      "  drft map data/configs/drft_on_dem_grid.json -o out/drft_on_dem_grid\n"
      "  drft compare data/dem_maps/paper out/drft_on_dem_grid -o out/compare\n"
      "Exit status: 0 written, 2 bad usage, a missing or malformed map.csv, or maps that share no cell.");
  cmd->callback([opts, &exit_code]() { exit_code = guarded([&] { return run_compare(*opts); }); });
}

}  // namespace drft::cli
