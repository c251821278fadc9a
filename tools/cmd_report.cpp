// drft report MAP_DIR... [-o FILE.html]
// The map explorer page, (re)built from existing map output directories: one DRFT or DEM map, or a
// DEM map beside a DRFT map with their disagreement outlined (docs/maps.md, "The explorer page").
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "drft/common/error.hpp"
#include "map_page.hpp"

namespace drft::cli {

namespace {

struct ReportOptions {
  std::vector<std::string> dirs;
  std::string out;  // default: DIR/map.html of the first directory
  bool quiet = false;
};

int run_report(const ReportOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string out = o.out.empty() ? (std::filesystem::path(o.dirs.front()) / "map.html").string() : o.out;
  const std::size_t bytes = write_map_page(o.dirs, out);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet) std::printf("report: wrote %s (%.2f MB) in %.2f s\n", out.c_str(), static_cast<double>(bytes) / 1e6, s);
  return kExitOk;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Interactive map explorer page (map.html) from map output directories");
  cmd->footer(
      "Examples:\n  drft report out/paper_map                        (writes out/paper_map/map.html)\n"
      "  drft report out/dem_map out/paper_dem_grid -o out/compare.html   (DEM beside DRFT)\n"
      "Exit status: 0 page written, 2 bad usage or a directory without a readable map.csv / map.json.");
  cmd->add_option("MAP_DIR", opts->dirs, "Output directories of drft map or drft dem map")->required();
  cmd->add_option("-o,--out", opts->out, "Page to write (default: map.html in the first directory)");
  cmd->add_flag("-q,--quiet", opts->quiet, "No summary line");
  cmd->callback([opts, &exit_code]() { exit_code = guarded([&] { return run_report(*opts); }); });
}

}  // namespace drft::cli
