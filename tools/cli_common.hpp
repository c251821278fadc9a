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
  std::vector<std::string> unsets; // --unset KEY (repeatable), applied before the --set overrides
  bool quiet = false;              // --quiet
  bool progress = false;           // --progress (force progress output)
  bool dry_run = false;            // --dry-run: check the config and the files it names, run nothing
};

// Thrown at a command's dry-run point (after the config and the files it names were read and checked,
// before anything is run or written); guarded() reports it and exits 0.
struct DryRunComplete {
  std::string what;  // what would have run, e.g. "1 impact (Fr 24.87, 45 deg, g 9.81 m/s^2)"
};

// The dry-run point of a command: throws DryRunComplete{what()} when --dry-run was given.
template <class What>
void dry_run_point(bool dry_run, const What& what) {
  if (dry_run) throw DryRunComplete{what()};
}

// Adds CONFIG, -o, --set, --unset, --quiet, --progress to a subcommand. `set_example` is a KEY=VALUE
// that this subcommand's config accepts, shown in --help.
void add_job_options(CLI::App& cmd, JobOptions& opts, const std::string& default_out,
                     const std::string& set_example);

// Adds --set and --unset (repeatable) with `set_example` in their help.
void add_override_options(CLI::App& cmd, std::vector<std::string>& sets, std::vector<std::string>& unsets,
                          const std::string& set_example);

// Apply the command line's overrides to a loaded config: every --unset, then every --set in order.
// A relative path given to a path key (a key named medium, bed, config, path or file) is relative to
// the working directory, where the user stands, not to the config's folder: it is made absolute here.
void apply_command_line(nlohmann::json& root, const std::vector<std::string>& sets,
                        const std::vector<std::string>& unsets);

// Load CONFIG.json and apply the command line's overrides (apply_command_line).
nlohmann::json load_config(const JobOptions& opts);

// CLI11's own usage errors in the project's form: "error: ..." and, when `args` (the command line)
// has a --set KEY VALUE split in two words, the KEY=VALUE hint. Install before adding subcommands.
void install_failure_message(CLI::App& app, const std::vector<std::string>& args);

// Run `body`, translating exceptions into "error: ..." on stderr and an exit
// status: ConfigError -> 2, any other drft::Error -> 3, anything else -> 3.
int guarded(const std::function<int()>& body);

// guarded() for a command that reads `config_file`: a ConfigError's message gains a hint when the file
// looks like a config of another command (config_kind.hpp), e.g. a map config given to drft run.
int guarded_job(const std::string& config_file, const std::string& command, const std::function<int()>& body);

// Progress is shown when stderr is a terminal or --progress was given, never with --quiet.
bool progress_enabled(const JobOptions& opts);

}  // namespace drft::cli
