#include "drft/dem/lammps_map.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>

#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/dem/lammps_classify.hpp"

namespace drft::dem {

namespace {

namespace fs = std::filesystem;

std::string lexical_absolute(const std::string& p) { return fs::absolute(fs::path(p)).lexically_normal().string(); }

// The deck of one case: the map's contact law and the case's impact, on the gravity's bed.
ImpactJob case_job(const DemMapSpec& spec, const Bed& bed, const MapCase& c) {
  ImpactJob job;
  job.contact = spec.contact;
  job.impact = dem_case_impact(spec, bed, c);
  job.output.frame_every_s = 0.0;
  job.resolved = {{"map_export", "lammps_map.json of the campaign"},
                  {"case",
                   {{"gravity_index", c.gravity_index}, {"angle_index", c.angle_index},
                    {"froude_index", c.froude_index}, {"position", c.repeat}, {"gravity_mps2", c.gravity_mps2},
                    {"froude", c.froude}, {"angle_deg", c.angle_deg}, {"launch_x_m", *job.impact.launch.x_m}}}};
  return job;
}

// Directory name of a gravity's shared data file (the first case of the gravity names it).
std::string gravity_dir(const DemMapSpec& spec, const MapCase& c) {
  return fs::path(case_directory_name(spec, c)).parent_path().string();
}

}  // namespace

nlohmann::json export_map_decks(const DemMapSpec& spec, const nlohmann::json& config, const std::string& config_dir,
                                const GravityBeds& beds, const LammpsExportOptions& options, const std::string& dir) {
  const MapGrid grid = dem_case_grid(spec);
  const std::string root = lexical_absolute(dir);
  ensure_directory(root + "/beds");
  nlohmann::json data_files = nlohmann::json::array();
  std::vector<std::string> data_path(grid.n_gravity());
  for (std::size_t g = 0; g < grid.n_gravity(); ++g) {  // one data file per gravity, boxing all its cases
    const Bed& bed = *beds.beds[g];
    std::optional<LammpsBox> box;
    std::string name;
    for (CellIndex k = 0; k < grid.size(); ++k) {
      const MapCase c = grid.at(k);
      if (c.gravity_index != g) continue;
      const LammpsBox b = lammps_box(bed, dem_case_impact(spec, bed, c));
      box = box ? box_union(*box, b) : b;
      if (name.empty()) name = gravity_dir(spec, c);
    }
    if (!box) continue;
    data_path[g] = root + "/beds/" + name + ".lammps.data";
    write_lammps_data(data_path[g], bed, *box);
    data_files.push_back(data_path[g]);
  }
  std::size_t decks = 0;
  nlohmann::json first;
  for (CellIndex k = 0; k < grid.size(); ++k) {
    const MapCase c = grid.at(k);
    const Bed& bed = *beds.beds[c.gravity_index];
    const std::string deck = root + "/cases/" + case_directory_name(spec, c);
    LammpsExportOptions o = options;
    o.data_file = fs::path(data_path[c.gravity_index]).lexically_relative(deck).string();
    nlohmann::json m = export_impact_deck(case_job(spec, bed, c), bed, o, deck);
    fs::remove(deck + "/run_all.sh");  // one run_all.sh at the top runs every deck
    if (decks++ == 0) first = std::move(m);
  }
  nlohmann::json manifest = {{"format", kLammpsMapFormat},
                             {"config", config},
                             {"config_dir", lexical_absolute(config_dir.empty() ? "." : config_dir)},
                             {"decks", decks},
                             {"data_files", data_files},
                             {"lammps_release", to_string(options.release)},
                             {"pair_coeff", first.value("pair_coeff", "")},
                             {"not_mapped", first.value("not_mapped", nlohmann::json::array())}};
  write_file_atomic(root + "/lammps_map.json", manifest.dump(2) + "\n");
  make_run_all_executable(root + "/run_all.sh");
  return manifest;
}

bool is_lammps_map_export(const std::string& dir) { return fs::exists(fs::path(dir) / "lammps_map.json"); }

nlohmann::json read_lammps_map_export(const std::string& dir) {
  const std::string path = (fs::path(dir) / "lammps_map.json").string();
  std::ifstream in(path);
  if (!in) throw ConfigError(path, path + ": cannot open (is DIR a `drft dem map --export-lammps` directory?)");
  nlohmann::json m;
  try {
    in >> m;
  } catch (const std::exception& e) {
    throw ConfigError(path, path + ": bad JSON: " + e.what());
  }
  if (!m.is_object() || m.value("format", "") != kLammpsMapFormat || !m.contains("config") ||
      !m.contains("config_dir")) {
    throw ConfigError(path, path + ": not a drft LAMMPS map export (format must be \"" + kLammpsMapFormat + "\")");
  }
  return m;
}

EvaluatorFactory lammps_map_evaluator_factory(const DemMapSpec& spec, const std::string& deck_root,
                                              const std::string& out_cases_dir) {
  auto shared = std::make_shared<const DemMapSpec>(spec);
  return [shared, deck_root, out_cases_dir]() -> CaseEvaluator {
    return [shared, deck_root, out_cases_dir](const MapCase& c) {
      const std::string name = case_directory_name(*shared, c);
      LammpsCaseResult r = classify_lammps_deck(deck_root + "/cases/" + name, "dem classify-lammps");
      r.summary["case"] = r.summary.at("config").at("case");
      write_lammps_case(r, out_cases_dir + "/" + name);
      return dem_map_row(r.result);
    };
  };
}

}  // namespace drft::dem
