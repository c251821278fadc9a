#include "cli_common.hpp"

#include <cstdio>
#include <exception>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/interrupt.hpp"
#include "drft/common/progress.hpp"

namespace drft::cli {

void add_job_options(CLI::App& cmd, JobOptions& opts, const std::string& default_out) {
  opts.out_dir = default_out;
  cmd.add_option("CONFIG", opts.config, "JSON configuration file (see data/configs/)")->required();
  cmd.add_option("-o,--out", opts.out_dir, "Output directory")->capture_default_str();
  cmd.add_option("--set", opts.sets,
                 "Override one config key: --set launch.angle_deg=30 (VALUE parsed as JSON, else a string); "
                 "repeatable")
      ->allow_extra_args(false);
  cmd.add_flag("-q,--quiet", opts.quiet, "No progress or summary lines on stderr/stdout");
  cmd.add_flag("--progress", opts.progress, "Show progress even when stderr is not a terminal");
}

nlohmann::json load_config(const JobOptions& opts) {
  nlohmann::json root = load_json_file(opts.config);
  for (const auto& s : opts.sets) apply_override(root, s);
  return root;
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUsage;
  } catch (const InterruptedError& e) {  // SIGINT / SIGTERM seen by a worker loop (interrupt.hpp)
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

bool progress_enabled(const JobOptions& opts) {
  if (opts.quiet) return false;
  return opts.progress || stderr_is_terminal();
}

}  // namespace drft::cli
