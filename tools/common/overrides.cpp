#include "drft/common/overrides.hpp"

#include <filesystem>

#include "drft/common/config_reader.hpp"

namespace drft {

namespace {

// True for a key whose value names a file: its last segment is one of the path keys of the configs.
bool is_path_key(const std::string& key) {
  const auto dot = key.rfind('.');
  const std::string last = dot == std::string::npos ? key : key.substr(dot + 1);
  return last == "medium" || last == "bed" || last == "config" || last == "path" || last == "file";
}

// A relative file path in a --set of a path key, made absolute against the working directory. A name
// without a folder or an extension (a medium preset such as paper_fit) is left alone.
std::string with_cwd_path(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || !is_path_key(assignment.substr(0, eq))) return assignment;
  const std::string text = assignment.substr(eq + 1);
  if (text.empty() || text.front() == '"' || text.front() == '{' || text.front() == '[') return assignment;
  const std::filesystem::path p(text);
  if (p.is_absolute() || (!p.has_parent_path() && !p.has_extension())) return assignment;
  return assignment.substr(0, eq + 1) + (std::filesystem::current_path() / p).lexically_normal().string();
}

}  // namespace

void apply_overrides(nlohmann::json& root, const std::vector<std::string>& sets,
                     const std::vector<std::string>& unsets) {
  for (const auto& k : unsets) apply_unset(root, k);
  for (const auto& s : sets) apply_override(root, with_cwd_path(s));
}

}  // namespace drft
