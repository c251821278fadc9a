// Running build/drft map from tests: scratch directories, small configs, captured output.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace drft::test {

struct CommandResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh, empty directory under the build tree.
inline std::string scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(DRFT_BUILD_DIR) / "test-out" / "map" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Runs `build/drft <args>` through the shell with stdout / stderr captured.
inline CommandResult run_drft(const std::string& args, const std::string& dir) {
  const std::string out = dir + "/cmd.out", err = dir + "/cmd.err";
  const std::string cmd = std::string("'") + DRFT_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// A small two-gravity map config on the generic medium.
inline nlohmann::json small_map_config(int n_froude, int n_angle) {
  return {{"gravity", {"earth", "bennu"}},
          {"projectile", {{"radius_m", 0.00808}, {"density_kgpm3", 2500}}},
          {"medium", "generic_li2013"},
          {"map",
           {{"froude", {{"min", 3.553}, {"max", 24.87}, {"count", n_froude}}},
            {"angle_deg", {{"min", 20}, {"max", 70}, {"count", n_angle}}}}}};
}

inline std::string write_config(const std::string& dir, const nlohmann::json& config) {
  const std::string path = dir + "/config.json";
  std::ofstream(path) << config.dump(2);
  return path;
}

// tests/data/dem_map/tiny_map.json (its bed config made absolute) with `changes` merged (RFC 7386),
// written to dir/config.json.
inline std::string tiny_dem_map_config(const std::string& dir, const nlohmann::json& changes = nlohmann::json::object()) {
  const std::string data = std::string(DRFT_SOURCE_DIR) + "/tests/data/dem_map";
  nlohmann::json c = nlohmann::json::parse(slurp(data + "/tiny_map.json"));
  c["bed"]["config"] = data + "/tiny_bed.json";
  c.merge_patch(changes);
  return write_config(dir, c);
}

// The rows of a map.csv text after its header, split at commas (a trailing empty field kept).
inline std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string field;
    std::istringstream ls(line);
    while (std::getline(ls, field, ',')) f.push_back(field);
    if (!line.empty() && line.back() == ',') f.push_back("");
    rows.push_back(f);
  }
  return rows;
}

inline std::size_t count_lines(const std::string& text) {
  std::size_t n = 0;
  for (char ch : text) n += ch == '\n';
  return n;
}

// Rows in a map checkpoint file (0 while it does not exist).
inline std::size_t checkpoint_rows(const std::string& path) {
  const std::size_t n = count_lines(slurp(path));
  return n > 0 ? n - 1 : 0;  // header line
}

}  // namespace drft::test
