// map.csv, streamed through a temporary file (renamed by commit()): the nine base columns
// (map_row.hpp), then the columns a map adds (a DEM map's impactor position), then the tail
// (exit state, end depth and travel).
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "drft/campaign/map_grid.hpp"
#include "drft/campaign/map_row.hpp"
#include "drft/common/atomic_file.hpp"

namespace drft {

// Writes ",value,value" for the added columns of one case.
using CsvExtraFields = std::function<void(std::ostream&, const MapCase&)>;

class MapCsvWriter {
 public:
  // `extra_header` is ",name,name" (empty: no added columns).
  MapCsvWriter(const std::string& path, double radius_m, const std::string& extra_header = "",
               CsvExtraFields extra = {});
  void row(const MapCase& c, const MapRow& r) { row(c, r, radius_m_); }
  // With the case's own radius (a generic map's cells may differ in it).
  void row(const MapCase& c, const MapRow& r, double radius_m);
  void commit() { file_.commit(); }

 private:
  AtomicFile file_;
  double radius_m_;
  CsvExtraFields extra_;
};

}  // namespace drft
