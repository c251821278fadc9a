#include "drft/common/file_provenance.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "drft/common/error.hpp"

namespace drft {

std::string fnv1a64_hex(const std::string& bytes) {
  return fnv1a64_hex(bytes, 14695981039346656037ULL);  // the standard offset basis (0xcbf29ce484222325)
}

std::string fnv1a64_hex(const std::string& bytes, std::uint64_t offset_basis) {
  std::uint64_t h = offset_basis;
  for (unsigned char ch : bytes) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw Error("cannot read " + path);
  return s.str();
}

FileProvenance file_provenance(const std::string& path_given, const std::string& resolved_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path abs = fs::absolute(fs::path(resolved_path), ec);
  if (ec) abs = fs::path(resolved_path);
  return {path_given, abs.lexically_normal().string(), fnv1a64_hex(read_file_bytes(resolved_path))};
}

nlohmann::json to_json(const FileProvenance& p) {
  return {{"path_given", p.path_given}, {"path_absolute", p.path_absolute}, {"content_fnv1a64", p.content_fnv1a64}};
}

}  // namespace drft
