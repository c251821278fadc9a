// Run metadata recorded in every output: versions of drft and of its libraries.
#pragma once

#include <nlohmann/json.hpp>

namespace drft {

// {drft_version, git_hash, build_type, compiler, sundials, gsl, eigen, nlohmann_json, created_utc}
nlohmann::json run_metadata();

// "drft 0.1.0 (git abc123)"
std::string version_string();

}  // namespace drft
