// Subcommand registration. Each add_*_command() adds one subcommand to `app`
// and stores its exit status in `exit_code` when it runs.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace drft::cli {

void add_run_command(CLI::App& app, int& exit_code);        // tools/cmd_run.cpp
void add_map_command(CLI::App& app, int& exit_code);        // tools/cmd_map.cpp
void add_dem_command(CLI::App& app, int& exit_code);        // tools/cmd_dem.cpp
void add_dem_map_command(CLI::App& dem, int& exit_code);    // tools/cmd_dem_map.cpp (under `dem`)
void add_dem_lammps_commands(CLI::App& dem, int& exit_code);  // tools/cmd_dem_lammps.cpp (under `dem`)
// `dem classify-lammps DIR` on a `dem map --export-lammps` directory: the map of the LAMMPS runs
// (tools/cmd_dem_map.cpp). OUT_DIR empty: DIR.
int classify_lammps_map(const std::string& dir, const std::string& out_dir, bool quiet);
void add_calibrate_command(CLI::App& app, int& exit_code);  // tools/cmd_calibrate.cpp
void add_report_command(CLI::App& app, int& exit_code);     // tools/cmd_report.cpp
void add_plot_command(CLI::App& app, int& exit_code);       // tools/cmd_plot.cpp
void add_compare_command(CLI::App& app, int& exit_code);    // tools/cmd_compare.cpp

}  // namespace drft::cli
