// map.csv (streamed) and map.json (architecture.md §6).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "drft/common/atomic_file.hpp"
#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_stats.hpp"
#include "drft/solver/map_spec.hpp"

namespace drft {

// Streams rows to DIR/map.csv through a temporary file; commit() renames it.
class MapCsvWriter {
 public:
  MapCsvWriter(const std::string& path, double radius_m);
  void row(const MapCase& c, const MapRow& r) { write_csv_row(file_.stream(), c, radius_m_, r); }
  void commit() { file_.commit(); }

 private:
  AtomicFile file_;
  double radius_m_;
};

// How the job ran (for map.json timings).
struct MapRunInfo {
  std::size_t threads = 1;
  std::size_t ranks = 1;
  bool resumed = false;
};

nlohmann::json map_summary_json(const MapSpec& spec, const MapGrid& grid, const MapResult& result,
                                const MapStats& stats, const MapRunInfo& info);

}  // namespace drft
