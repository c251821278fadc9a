#include "cli_common.hpp"

#include <cstdio>
#include <exception>

#include "config_kind.hpp"
#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/overrides.hpp"
#include "drft/common/cancel.hpp"
#include "drft/common/progress.hpp"

namespace drft::cli {

void add_override_options(CLI::App& cmd, std::vector<std::string>& sets, std::vector<std::string>& unsets,
                          const std::string& set_example) {
  cmd.add_option("--set", sets,
                 "Override one config key: --set " + set_example +
                     " (one word KEY=VALUE; VALUE parsed as JSON, else a string; a relative path is relative to "
                     "the working directory); repeatable")
      ->allow_extra_args(false);
  cmd.add_option("--unset", unsets,
                 "Remove one config key, applied before --set: --unset launch.froude --set launch.speed_mps=3; "
                 "repeatable")
      ->allow_extra_args(false);
}

void add_job_options(CLI::App& cmd, JobOptions& opts, const std::string& default_out,
                     const std::string& set_example) {
  opts.out_dir = default_out;
  cmd.add_option("CONFIG", opts.config, "JSON configuration file (see data/configs/)")->required();
  cmd.add_option("-o,--out", opts.out_dir, "Output directory (created if absent)")->capture_default_str();
  add_override_options(cmd, opts.sets, opts.unsets, set_example);
  cmd.add_flag("-q,--quiet", opts.quiet, "No progress or summary lines on stderr/stdout");
  cmd.add_flag("--progress", opts.progress, "Show progress even when stderr is not a terminal");
  cmd.add_flag("--dry-run", opts.dry_run,
               "Read and check the config and the files it names, say what would run, run and write nothing");
}

void apply_command_line(nlohmann::json& root, const std::vector<std::string>& sets,
                        const std::vector<std::string>& unsets) {
  apply_overrides(root, sets, unsets);
}

nlohmann::json load_config(const JobOptions& opts) {
  nlohmann::json root = load_json_file(opts.config);
  apply_command_line(root, opts.sets, opts.unsets);
  return root;
}

void install_failure_message(CLI::App& app, const std::vector<std::string>& args) {
  bool split_set = false;  // "--set KEY VALUE": the VALUE becomes an unexpected argument
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == "--set" && args[i + 1].find('=') == std::string::npos) split_set = true;
  }
  app.failure_message([split_set](const CLI::App*, const CLI::Error& e) {
    std::string msg = std::string("error: ") + e.what() + "\n";
    if (split_set) {
      msg += "hint: --set takes one word KEY=VALUE (--set gravity=moon, not --set gravity moon); "
             "quote a VALUE with spaces: --set 'gravity=[\"earth\", \"moon\"]'\n";
    }
    msg += "Run the command with --help for its options.\n";
    return msg;
  });
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const DryRunComplete& d) {
    std::printf("config OK: %s (--dry-run: nothing run, nothing written)\n", d.what.c_str());
    return kExitOk;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUsage;
  } catch (const InterruptedError& e) {  // a job stopped by its cancel token (cli_interrupt.hpp)
    std::fprintf(stderr, "%s\n", e.what());
    return kExitInterrupted;
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitRuntime;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: out of memory\n");
    return kExitRuntime;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: internal: %s\n", e.what());
    return kExitRuntime;
  }
}

int guarded_job(const std::string& config_file, const std::string& command, const std::function<int()>& body) {
  return guarded([&] {
    try {
      return body();
    } catch (const ConfigError& e) {
      throw ConfigError(e.path(), e.what() + wrong_command_hint(config_file, command));
    }
  });
}

bool progress_enabled(const JobOptions& opts) {
  if (opts.quiet) return false;
  return opts.progress || stderr_is_terminal();
}

}  // namespace drft::cli
