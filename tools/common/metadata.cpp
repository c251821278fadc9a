#include "drft/common/metadata.hpp"

#include <ctime>
#include <string>

#include <Eigen/Core>
#include <gsl/gsl_version.h>
#include <sundials/sundials_config.h>

#include "drft/common/build_info.hpp"
#include "drft/common/git_hash.hpp"

namespace drft {

std::string version_string() {
  return std::string("drft ") + build_info::kVersion + " (git " + build_info::kGitHash + ")";
}

nlohmann::json run_metadata() {
  char stamp[32] = {0};
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return {
      {"drft_version", build_info::kVersion},
      {"git_hash", build_info::kGitHash},
      {"build_type", build_info::kBuildType},
      {"compiler", build_info::kCompiler},
      {"sundials", SUNDIALS_VERSION},
      {"gsl", GSL_VERSION},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                    std::to_string(EIGEN_MINOR_VERSION)},
      {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                            std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                            std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
      {"created_utc", stamp},
  };
}

}  // namespace drft
