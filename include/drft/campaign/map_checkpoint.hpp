// Resume checkpoint of a map: one line per finished case, appended and flushed as
// cases finish, so a killed run (even kill -9) loses at most the case in flight.
// The first line names the configuration (a fingerprint of the resolved config),
// so a checkpoint is never applied to a different map.
#pragma once

#include <cstdio>
#include <string>

#include "drft/campaign/map_builder.hpp"

namespace drft {

// 16 hex digits (FNV-1a 64) of the text.
std::string map_fingerprint(const std::string& resolved_config_text);

// Rows of a checkpoint file. Missing file: empty. Truncated or malformed lines are
// skipped. Throws ConfigError when the file belongs to another configuration.
RowStore read_checkpoint(const std::string& path, const std::string& fingerprint, CellIndex grid_size);

class CheckpointWriter {
 public:
  // Rewrites the file atomically with the header and `keep` (a resumed run's rows, so
  // a truncated last line never stays), then opens it for appending.
  CheckpointWriter(std::string path, const std::string& fingerprint, const RowStore* keep);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  void append(CellIndex cell, const MapRow& row);  // written and flushed at once
  void remove();  // the map is complete: delete the file

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace drft
