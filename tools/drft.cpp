// drft: granular impact outcomes across gravities (DRFT solver, 2D DEM, maps).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "drft/common/error.hpp"
#include "drft/common/metadata.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "drft: predict ricochet, roll-out or full-stop of a disc hitting a granular bed\n"
      "(Dynamic Resistive Force Theory with exact Froude scaling, plus a 2D DEM for calibration)."};
  app.set_version_flag("--version", drft::version_string());
  app.require_subcommand(1);
  app.fallthrough();
  drft::cli::install_failure_message(app, std::vector<std::string>(argv, argv + argc));
  int exit_code = 0;
  // subcommands are registered here (see commands.hpp)
  drft::cli::add_run_command(app, exit_code);
  drft::cli::add_map_command(app, exit_code);
  drft::cli::add_dem_command(app, exit_code);
  drft::cli::add_calibrate_command(app, exit_code);
  drft::cli::add_report_command(app, exit_code);
  drft::cli::add_plot_command(app, exit_code);
  drft::cli::add_compare_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : drft::kExitUsage;
  }
  return exit_code;
}
