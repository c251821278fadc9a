#include "drft/campaign/map_checkpoint.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/file_provenance.hpp"

namespace drft {
namespace {
const char* const kMagic = "drft-map-checkpoint v1 ";

// A header shown in a message: printable ASCII only, at most 80 characters.
std::string json_safe(const std::string& s) {
  std::string o;
  for (char c : s.substr(0, 80)) o += (c >= 32 && c < 127) ? c : '?';
  return s.size() > 80 ? o + "..." : o;
}
}  // namespace

// FNV-1a with an offset basis one digit short of the standard 14695981039346656037: kept as it is,
// since every existing checkpoint is keyed by it (content hashes in summaries use the standard
// FNV-1a 64, drft/common/file_provenance.hpp).
std::string map_fingerprint(const std::string& text) { return fnv1a64_hex(text, 1469598103934665603ULL); }

RowStore parse_checkpoint(const std::string& content, const std::string& origin, const std::string& fingerprint,
                          CellIndex grid_size) {
  RowStore rows;
  std::size_t pos = content.find('\n');
  if (pos == std::string::npos) return rows;  // not even a complete header: start afresh
  const std::string header = content.substr(0, pos);
  if (header != kMagic + fingerprint) {
    throw ConfigError(origin, origin + ": checkpoint belongs to another map configuration (" + json_safe(header) +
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

double checkpoint_size_limit(CellIndex grid_size) {
  return static_cast<double>(grid_size) * static_cast<double>(kMaxCheckpointLineBytes) + 4096.0;
}

void check_checkpoint_size(const std::string& path, double bytes, CellIndex grid_size) {
  const double limit = checkpoint_size_limit(grid_size);
  if (bytes <= limit) return;
  char buf[256];
  std::snprintf(buf, sizeof buf, ": checkpoint is %.3g bytes, more than a map of %llu cases can write (at most %.3g "
                "bytes, %zu per case); remove it or run without --resume", bytes,
                static_cast<unsigned long long>(grid_size), limit, kMaxCheckpointLineBytes);
  throw ConfigError(path, path + buf);
}

RowStore read_checkpoint(const std::string& path, const std::string& fingerprint, CellIndex grid_size) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) return {};  // missing: start afresh
  check_checkpoint_size(path, static_cast<double>(bytes), grid_size);
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_checkpoint(content, path, fingerprint, grid_size);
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
