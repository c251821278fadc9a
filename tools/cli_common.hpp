// Shared command-line plumbing: config loading with --set overrides, error
// reporting with the project's exit codes, output directories.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace drft::cli {

// Options every job-running subcommand shares.
struct JobOptions {
  std::string config;              // CONFIG.json
  std::string out_dir;             // -o DIR
  std::vector<std::string> sets;   // --set KEY=VALUE (repeatable)
  bool quiet = false;              // --quiet
  bool progress = false;           // --progress (force progress output)
};

// Adds CONFIG, -o, --set, --quiet, --progress to a subcommand.
void add_job_options(CLI::App& cmd, JobOptions& opts, const std::string& default_out);

// Load CONFIG.json and apply every --set in order.
nlohmann::json load_config(const JobOptions& opts);

// Run `body`, translating exceptions into "error: ..." on stderr and an exit
// status: ConfigError -> 2, any other drft::Error -> 3, anything else -> 3.
int guarded(const std::function<int()>& body);

// Progress is shown when stderr is a terminal or --progress was given, never with --quiet.
bool progress_enabled(const JobOptions& opts);

}  // namespace drft::cli
