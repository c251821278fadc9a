// The impact of data/configs/paper_example.json without trajectory output: the case the solver
// benchmarks time.
#pragma once

#include <string>

#include "drft/common/config_reader.hpp"
#include "drft/solver/impact_config.hpp"

namespace drft::bench {

inline ImpactSpec paper_example_spec() {
  Json j = load_json_file(std::string(DRFT_SOURCE_DIR) + "/data/configs/paper_example.json");
  j["output"]["trajectory"] = false;
  return read_impact_config(j, std::string(DRFT_SOURCE_DIR) + "/data/configs");
}

}  // namespace drft::bench
