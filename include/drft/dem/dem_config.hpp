// JSON configs of `drft dem bed|impact|intrude` -> resolved specs (SI,
// angles in degrees in JSON, radians in the specs). Every key is checked
// with its JSON path; unknown keys are errors. docs/dem.md lists the keys.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/common/config_reader.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/contact_law.hpp"
#include "drft/dem/impact.hpp"
#include "drft/dem/intrusion.hpp"
#include "drft/dem/work_bounds.hpp"

namespace drft::dem {

enum class FrameFormat { None, Dump, Vtk, Both };

struct OutputSpec {
  int sample_every_steps = 10;
  double frame_every_s = 0.0;   // 0: no frames
  FrameFormat frames = FrameFormat::Both;
  DemLimits limits;             // time.max_steps, output.max_rows, output.max_frames
};

struct RelaxSpec {
  double gravity_mps2 = 9.81;
  SettleSpec settle;
};

struct BedJob {
  ContactParams contact;
  DepositSpec deposit;                 // used when import_path is empty
  std::string import_path;             // resolved against the config directory
  ImportOptions import_options;
  std::optional<RelaxSpec> regravitate;
  std::string bed_file = "bed.bed";    // inside the output directory
  OutputSpec output;
  nlohmann::json resolved;             // the fully resolved config
};

struct ImpactJob {
  ContactParams contact;
  std::string bed_path;
  std::string bed_path_given;          // as written in the config (summaries' bed_file.path_given)
  std::optional<double> gravity_mps2;  // re-gravitate the bed first when it differs from the bed's
  SettleSpec relax;
  ImpactSpec impact;
  OutputSpec output;
  nlohmann::json resolved;
};

struct IntrudeJob {
  ContactParams contact;
  std::string bed_path;
  std::string bed_path_given;          // as written in the config (summaries' bed_file.path_given)
  std::optional<double> gravity_mps2;
  SettleSpec relax;
  bool plate = true;
  PlateSpec plate_spec;
  DiscIntrusionSpec disc_spec;
  std::optional<std::pair<double, double>> fit_depth_m;  // slope fit window
  OutputSpec output;
  nlohmann::json resolved;
};

// `config_dir` resolves relative paths (bed files, imports).
BedJob read_bed_job(const nlohmann::json& root, const std::string& config_dir);
ImpactJob read_impact_job(const nlohmann::json& root, const std::string& config_dir);
IntrudeJob read_intrude_job(const nlohmann::json& root, const std::string& config_dir);

// The resolved form of a settle or relax spec.
nlohmann::json to_json(const SettleSpec& settle);

// The `outcome` object of an impact or DEM map config (impact_outcome.hpp), and its resolved form.
ImpactOutcomeOptions read_impact_outcome(ConfigReader& outcome);
nlohmann::json to_json(const ImpactOutcomeOptions& options);


}  // namespace drft::dem
