#include "drft/campaign/map_checkpoint.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"

namespace drft {
namespace {
const char* const kMagic = "drft-map-checkpoint v1 ";
}

std::string map_fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

RowStore read_checkpoint(const std::string& path, const std::string& fingerprint, CellIndex grid_size) {
  RowStore rows;
  std::ifstream in(path, std::ios::binary);
  if (!in) return rows;
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = content.find('\n');
  if (pos == std::string::npos) return rows;  // not even a complete header: start afresh
  const std::string header = content.substr(0, pos);
  if (header != kMagic + fingerprint) {
    throw ConfigError(path, path + ": checkpoint belongs to another map configuration (" + header +
                                "); remove it or run without --resume");
  }
  ++pos;
  while (pos < content.size()) {
    const std::size_t end = content.find('\n', pos);
    if (end == std::string::npos) break;  // truncated last line (killed mid-write)
    CellIndex cell = 0;
    MapRow row;
    if (parse_checkpoint_line(content.substr(pos, end - pos), cell, row) && cell < grid_size) {
      rows[cell] = std::move(row);
    }
    pos = end + 1;
  }
  return rows;
}

CheckpointWriter::CheckpointWriter(std::string path, const std::string& fingerprint, const RowStore* keep)
    : path_(std::move(path)) {
  {
    AtomicFile f(path_);
    f.stream() << kMagic << fingerprint << '\n';
    if (keep != nullptr) {
      std::vector<CellIndex> cells;
      cells.reserve(keep->size());
      for (const auto& kv : *keep) cells.push_back(kv.first);
      std::sort(cells.begin(), cells.end());
      for (CellIndex c : cells) f.stream() << checkpoint_line(c, keep->at(c));
    }
    f.commit();
  }
  file_ = std::fopen(path_.c_str(), "ab");
  if (file_ == nullptr) throw Error(path_ + ": cannot open checkpoint for appending");
}

CheckpointWriter::~CheckpointWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void CheckpointWriter::append(CellIndex cell, const MapRow& row) {
  if (file_ == nullptr) return;
  const std::string line = checkpoint_line(cell, row);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0) {
    throw Error(path_ + ": checkpoint write failed");
  }
}

void CheckpointWriter::remove() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace drft
