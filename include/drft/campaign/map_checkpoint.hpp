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

// The longest line a case can write (a row with its reason and exit state is a few hundred
// bytes); a checkpoint larger than grid_size lines of this is not one this map wrote.
inline constexpr std::size_t kMaxCheckpointLineBytes = 4096;

// Rows of a checkpoint file. Missing file: empty. Truncated or malformed lines are
// skipped. Throws ConfigError when the file belongs to another configuration or is larger
// than the map could have written (check_checkpoint_size).
RowStore read_checkpoint(const std::string& path, const std::string& fingerprint, CellIndex grid_size);
// The same from the file's content; `origin` names it in messages.
RowStore parse_checkpoint(const std::string& content, const std::string& origin, const std::string& fingerprint,
                          CellIndex grid_size);
// ConfigError when `bytes` exceeds grid_size x kMaxCheckpointLineBytes (+ the header).
void check_checkpoint_size(const std::string& path, double bytes, CellIndex grid_size);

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
