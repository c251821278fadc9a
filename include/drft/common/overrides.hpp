// The `--set KEY=VALUE` / `--unset KEY` overrides of a loaded config, as the CLI and the Python
// module apply them (the same function, so a run from either gives the same result).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace drft {

// Every unset, then every set in order (apply_unset / apply_override of config_reader.hpp). A
// relative file path given to a path key (a key whose last segment is medium, bed, config, path or
// file) is relative to the working directory, not to the config's folder: it is made absolute
// here. A bare name (no folder, no extension, such as the medium preset paper_fit) is left alone.
void apply_overrides(nlohmann::json& root, const std::vector<std::string>& sets,
                     const std::vector<std::string>& unsets);

}  // namespace drft
