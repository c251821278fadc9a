// Plate runs of `drft calibrate`: planning (start point, path, fit window for
// each (beta, gamma)), execution on a bed, per-run result files (--resume), and
// a thread pool over the independent runs.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/calibration/spec.hpp"
#include "drft/common/cancel.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/calibration.hpp"
#include "drft/dem/contact_law.hpp"
#include "drft/dem/intrusion.hpp"

namespace drft::calibration {

namespace calib = drft::dem::calib;

// Which bed a run uses: the main bed, the wall check's, the gravity check's, or a replica (an
// independently settled copy of the main bed, `replicas.seeds`).
enum class BedKind { Main = 0, Wide = 1, Gravity = 2, Replica = 3 };

struct RunSpec {
  std::string id;         // file name stem, e.g. "grid_b-60_g30"
  std::string group;      // grid | speed_halving | wall | gravity | lambda
  BedKind bed = BedKind::Main;
  int replica = 0;        // Replica: 1-based index into spec.replica_seeds (0 otherwise)
  std::uint64_t replica_seed = 0;
  double beta_deg = 0.0, gamma_deg = 0.0;
  double froude = 0.0;    // lambda runs: v / sqrt(g R)
  dem::PlateSpec plate;   // drive (angles in radians)
  calib::PlateWindow window;
  bool constant_depth = false;  // gamma = 0: mean force over depth
  bool cavity = false;          // start inside the bed: grains overlapping the plate are removed first
  double estimated_steps = 0.0;
  nlohmann::json to_json() const;
};

struct RunResult {
  RunSpec spec;
  std::vector<dem::IntrusionSample> samples;
  double dt_s = 0.0, wall_seconds = 0.0;
  std::int64_t steps = 0;
  std::string dt_warning;
  int removed_grains = 0;
  bool from_cache = false;
};

// Geometry of the beds the runs see (for planning).
struct BedGeometry {
  double left_x_m = 0.0, right_x_m = 0.0, floor_z_m = 0.0;
  double mean_diameter_m = 0.0, min_radius_m = 0.0;
};
BedGeometry bed_geometry(const dem::Bed& bed);

// One plate run at (beta, gamma) [deg] and drive speed on a bed (layout above).
RunSpec plan_plate_run(const CalibrationSpec& spec, const BedGeometry& bed, const dem::ContactLaw& law,
                       const dem::Bed& grains_for_dt, double beta_deg, double gamma_deg, double speed_mps);

// The beds of a calibration: main, wide and gravity (null when their check is off), then one per
// replica seed, in spec order.
struct CalibrationBeds {
  const dem::Bed* main = nullptr;
  const dem::Bed* wide = nullptr;
  const dem::Bed* gravity = nullptr;
  std::vector<const dem::Bed*> replicas;
  const dem::Bed* of(const RunSpec& r) const;  // the bed a run uses (null: not built)
};

// Every run of the calibration: grid, speed halving, wall, gravity, lambda, then the grid and lambda
// runs again on each replica bed (ids with the suffix _s<seed>).
std::vector<RunSpec> plan_all_runs(const CalibrationSpec& spec, const CalibrationBeds& beds, const dem::ContactLaw& law);

// Run one plate intrusion (removing the grains under the plate first when spec.cavity). A requested
// `cancel` (may be null) stops it within 1000 DEM steps with InterruptedError.
RunResult execute_run(const RunSpec& spec, const dem::Bed& bed, const dem::ContactLaw& law,
                      const CancelToken* cancel = nullptr);

// Per-run results file (atomic). load_run returns nothing when the file is absent
// or was made for a different spec.
void save_run(const std::string& path, const RunResult& r);
std::optional<RunResult> load_run(const std::string& path, const RunSpec& spec);

// Runs every spec on `threads` threads; results in spec order. With `resume`, a
// run whose results file in `run_dir` matches its spec is loaded instead of run.
// `on_done(result, finished_weight, total_weight)` is called (serialised) after each run. A requested
// `cancel` stops every thread (finished runs keep their results files) and throws InterruptedError.
using RunDone = std::function<void(const RunResult&, double, double)>;
std::vector<RunResult> run_all(const std::vector<RunSpec>& specs, const CalibrationBeds& beds,
                               const dem::ContactLaw& law, int threads, bool resume, const std::string& run_dir,
                               const RunDone& on_done, const CancelToken* cancel = nullptr);

}  // namespace drft::calibration
