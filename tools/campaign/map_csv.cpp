#include "drft/campaign/map_csv.hpp"

namespace drft {

MapCsvWriter::MapCsvWriter(const std::string& path, double radius_m, const std::string& extra_header,
                           CsvExtraFields extra)
    : file_(path), radius_m_(radius_m), extra_(std::move(extra)) {
  file_.stream() << map_csv_header() << extra_header << ',' << map_csv_tail_header() << '\n';
}

void MapCsvWriter::row(const MapCase& c, const MapRow& r, double radius_m) {
  std::ostream& out = file_.stream();
  write_csv_fields(out, c, radius_m, r);
  if (extra_) extra_(out, c);
  out << ',';
  write_csv_tail(out, r);
}

}  // namespace drft
