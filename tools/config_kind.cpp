#include "config_kind.hpp"

#include <fstream>

namespace drft::cli {

namespace {

struct Kind {
  const char* command;
  const char* why;  // the sections that give it away
};

Kind classify(const nlohmann::json& r) {
  auto has = [&r](const char* k) { return r.contains(k); };
  if (has("grid") || has("fourier") || has("checks")) return {"calibrate", "grid / fourier / checks sections"};
  if (has("map") && (has("bed") || has("contact") || has("relax"))) return {"dem map", "map and bed sections"};
  if (has("map")) return {"map", "a map section"};
  if (has("grains") || has("box") || has("bed_file") || has("settle")) return {"dem bed", "grains / box sections"};
  if (has("bed") && (has("body") || has("plate") || has("disc"))) return {"dem intrude", "bed and body sections"};
  if (has("bed") && has("launch")) return {"dem impact", "bed and launch sections"};
  if (has("launch") && (has("medium") || has("solver"))) return {"run", "launch and medium sections"};
  return {"", ""};
}

}  // namespace

std::string guess_command(const nlohmann::json& root) {
  return root.is_object() ? classify(root).command : "";
}

std::string wrong_command_hint(const std::string& config_file, const std::string& command) {
  if (config_file.empty()) return "";
  std::ifstream in(config_file);
  const nlohmann::json root = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!root.is_object()) return "";
  const Kind k = classify(root);
  if (*k.command == '\0' || command == k.command) return "";
  const std::string kind = k.command;
  if (command == "dem export-lammps" && (kind == "dem impact" || kind == "dem intrude")) return "";  // exports both
  return " (" + config_file + " looks like a `drft " + k.command + "` config: it has " + k.why +
         "; run it with drft " + k.command + ")";
}

}  // namespace drft::cli
