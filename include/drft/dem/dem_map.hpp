// DEM behaviour maps (`drft dem map`, docs/dem_maps.md): the seed paper's DEM study. One settled
// Earth bed, re-gravitated once per gravity (the paper's "depressurised" bed) and cached; every
// (gravity, angle, Fr) cell run at `positions` impactor positions `position_spacing` grain
// diameters apart; each case is an impact judged by the outcome rules for grains
// (impact_outcome.hpp). The cases run on the campaign engine (drft_campaign) through
// `dem_map_evaluator_factory`; this library never depends on the DRFT solver.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_axes.hpp"
#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_row.hpp"
#include "drft/campaign/map_runner.hpp"
#include "drft/campaign/map_stats.hpp"
#include "drft/common/cancel.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_job.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/dem/impact.hpp"

namespace drft::dem {

struct DemMapSpec : MapAxes {
  // The Earth bed: a bed file, or a `drft dem bed` config that builds it (then cached).
  std::string bed_path;
  std::string bed_config_path;
  std::string bed_path_given;           // either of them as written in the config (not in `resolved`)
  ContactParams contact;
  ImpactSpec impact;                    // projectile, launch height / spin / base x, outcome, time step
  SettleSpec relax;                     // relaxation after each change of gravity
  int positions = 2;                    // impactor positions per cell (the paper's repeat)
  double position_spacing_grain_diameters = 4.0;
  bool case_trajectories = true;        // write cases/<case>/trajectory.csv
  // (Fr, angle [deg]) cases whose trajectories at every gravity collapse.png overlays; the nearest
  // grid cells are used. Default: the six corner cases Fr 5 and 24 at 20, 45 and 70 deg.
  std::vector<std::array<double, 2>> collapse_cases;
  MapDebugOptions debug;
  nlohmann::json resolved;              // the fully resolved config (map.json, fingerprint)
};

// Read a whole `drft dem map` config (`config_dir` resolves relative paths). ConfigError names the path.
DemMapSpec read_dem_map_config(const nlohmann::json& root, const std::string& config_dir, bool force);

// The case grid (cells x positions) and the cell grid (one repeat) of a spec.
MapGrid dem_case_grid(const DemMapSpec& spec);
MapGrid dem_cell_grid(const DemMapSpec& spec);

// Launch x of a repeat's centre: the base x (launch.x_m, default left wall + 0.2 width) plus
// repeat x spacing x the bed's mean grain diameter.
double repeat_launch_x_m(const DemMapSpec& spec, const Bed& bed, std::size_t repeat);

// One bed per gravity of the spec, in spec order.
struct GravityBeds {
  std::vector<std::shared_ptr<const Bed>> beds;
  std::vector<nlohmann::json> info;     // per gravity: source, relaxation, packing, surface
};

// The Earth bed (loaded, or built from its config) and one re-gravitated copy per other gravity,
// each cached in beds_dir (<name>.bed with a <name>.json fingerprint) and reused when the
// fingerprint (bed source, contact law, relaxation, gravity) matches. `warnings` collects notes
// for the user (a bed settled with another contact law, a relaxation that did not converge).
GravityBeds prepare_gravity_beds(const DemMapSpec& spec, const std::string& beds_dir,
                                 std::vector<std::string>& warnings, const PhaseProgressFn& progress = nullptr);

// The impact of one case: the spec's impact at the case's Fr, angle and position on `bed`.
ImpactSpec dem_case_impact(const DemMapSpec& spec, const Bed& bed, const MapCase& c);

// The map row of a judged impact (outcome, depth and end time in R and sqrt(R/g), exit for ricochets).
MapRow dem_map_row(const ImpactResult& r);

// Directory name of a case under DIR/cases/.
std::string case_directory_name(const DemMapSpec& spec, const MapCase& c);

// Evaluators running each case as a DEM impact on its gravity's bed; writes
// cases_dir/<case>/summary.json (and trajectory.csv) and returns the row. A requested `cancel`
// (may be null; it must outlive the evaluators) stops a running case within 1000 DEM steps.
EvaluatorFactory dem_map_evaluator_factory(const DemMapSpec& spec, const GravityBeds& beds,
                                           const std::string& cases_dir, const CancelToken* cancel = nullptr);

// Cell codes from the case codes (combine_repeats over the positions of each cell).
std::vector<CellCode> combine_case_codes(const MapGrid& case_grid, const std::vector<CellCode>& case_codes);

// map.json of a DEM map from the rows of every case (grid order): the resolved config, the grid and
// the speeds per gravity, the beds, counts, per-gravity area fractions of the cell outcomes (the
// agreed outcome of the positions, or mixed), agreement of the positions, cross-gravity agreement
// (all cells, and cells decided at both gravities), the trajectory collapse, the cost per case
// (wall and CPU time, effective and integrated particle-steps, from cases_dir/<case>/summary.json).
nlohmann::json dem_map_json(const DemMapSpec& spec, const MapGrid& case_grid, const std::vector<MapRow>& rows,
                            const MapResult& result, const GravityBeds& beds, const nlohmann::json& collapse,
                            const MapRunInfo& info, const std::string& cases_dir);

// Earth-vs-other-gravity trajectory collapse: for every case present at gravity 0 and g, the
// largest |dx| / D and |dz| / D between the two paths in scaled time over their common window
// (D = 2R), read back from the cases' trajectory.csv; worst and median per gravity.
nlohmann::json trajectory_collapse_json(const DemMapSpec& spec, const MapGrid& case_grid, const std::string& cases_dir);

}  // namespace drft::dem
