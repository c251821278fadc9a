#include "drft/campaign/map_compare.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "drft/common/error.hpp"

namespace drft {

namespace {

bool same_cell(const CompareCell& a, const CompareCell& b) {
  return same_axis_value(a.gravity_mps2, b.gravity_mps2) && same_axis_value(a.froude, b.froude) &&
         same_axis_value(a.angle_deg, b.angle_deg);
}

bool decided(CellCode c) { return c == CellCode::Ricochet || c == CellCode::RollOut || c == CellCode::FullStop; }

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  std::size_t n = 0;
  for (double x : v) {
    if (std::isfinite(x)) s += x, ++n;
  }
  return n > 0 ? s / static_cast<double>(n) : std::nan("");
}

double median_of(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The ratio farthest from 1 (in log), or NaN.
double worst_ratio(const std::vector<double>& r) {
  double w = std::nan("");
  for (double x : r) {
    if (!std::isfinite(w) || std::fabs(std::log(x)) > std::fabs(std::log(w))) w = x;
  }
  return w;
}

double worst_abs(const std::vector<double>& d) {
  double w = std::nan("");
  for (double x : d) {
    if (!std::isfinite(w) || std::fabs(x) > std::fabs(w)) w = x;
  }
  return w;
}

// Agreement, confusion and ratios over the matched cells of one gravity (g < 0: all).
nlohmann::json summarise(const MapComparison& m, double g) {
  std::size_t cells = 0, both_decided = 0, agree = 0;
  std::map<std::string, std::size_t> reference_apart;
  std::array<std::array<std::size_t, 3>, 3> confusion{};
  std::vector<double> depth, exit_fr, exit_angle;
  for (std::size_t k = 0; k < m.reference.size(); ++k) {
    const CompareCell& a = m.reference[k];
    const CompareCell& b = m.prediction[k];
    if (g >= 0.0 && !same_axis_value(a.gravity_mps2, g)) continue;
    ++cells;
    if (!decided(a.code)) {
      ++reference_apart[cell_code_name(a.code)];
      continue;
    }
    if (!decided(b.code)) {
      ++reference_apart["prediction_" + cell_code_name(b.code)];
      continue;
    }
    ++both_decided;
    ++confusion[static_cast<std::size_t>(a.code)][static_cast<std::size_t>(b.code)];
    if (a.code != b.code) continue;
    ++agree;
    if (a.depth_over_radius > 0.0 && b.depth_over_radius > 0.0) depth.push_back(b.depth_over_radius / a.depth_over_radius);
    if (a.code == CellCode::Ricochet && a.exit_froude > 0.0 && b.exit_froude > 0.0) {
      exit_fr.push_back(b.exit_froude / a.exit_froude);
      exit_angle.push_back(b.exit_angle_deg - a.exit_angle_deg);
    }
  }
  nlohmann::json conf = nlohmann::json::array();
  for (const auto& row : confusion) conf.push_back(row);
  return {{"cells", cells},
          {"decided_in_both", both_decided},
          {"agreeing", agree},
          {"agreement", both_decided > 0 ? static_cast<double>(agree) / static_cast<double>(both_decided) : 0.0},
          {"counted_apart", reference_apart},
          {"confusion", {{"rows", "reference: ricochet, roll_out, full_stop"},
                         {"columns", "prediction: ricochet, roll_out, full_stop"},
                         {"counts", conf}}},
          {"max_depth_ratio", {{"cells", depth.size()}, {"median", number_or_null(median_of(depth))},
                               {"worst", number_or_null(worst_ratio(depth))}}},
          {"exit_froude_ratio", {{"cells", exit_fr.size()}, {"median", number_or_null(median_of(exit_fr))},
                                 {"worst", number_or_null(worst_ratio(exit_fr))}}},
          {"exit_angle_difference_deg", {{"cells", exit_angle.size()}, {"median", number_or_null(median_of(exit_angle))},
                                         {"worst", number_or_null(worst_abs(exit_angle))}}}};
}

}  // namespace

bool same_axis_value(double a, double b) {
  return std::fabs(a - b) <= 1e-6 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

std::vector<CompareCell> cells_from_cases(const std::vector<CompareCell>& cases) {
  std::vector<std::vector<const CompareCell*>> groups;
  for (const CompareCell& c : cases) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return same_cell(*g.front(), c); });
    if (it == groups.end()) {
      groups.push_back({&c});
    } else {
      it->push_back(&c);
    }
  }
  std::vector<CompareCell> cells;
  for (const auto& g : groups) {
    std::vector<CellCode> codes;
    for (const CompareCell* c : g) codes.push_back(c->code);
    CompareCell cell = *g.front();
    cell.code = combine_repeats(codes.data(), codes.size());
    std::vector<double> depth, fr, angle;
    for (const CompareCell* c : g) {
      if (c->code != cell.code) continue;
      depth.push_back(c->depth_over_radius);
      fr.push_back(c->exit_froude);
      angle.push_back(c->exit_angle_deg);
    }
    cell.depth_over_radius = mean_of(depth);
    cell.exit_froude = mean_of(fr);
    cell.exit_angle_deg = mean_of(angle);
    cells.push_back(cell);
  }
  return cells;
}

MapComparison compare_maps(const std::vector<CompareCell>& reference, const std::vector<CompareCell>& prediction) {
  MapComparison m;
  for (const CompareCell& a : reference) {
    const auto it = std::find_if(prediction.begin(), prediction.end(), [&](const CompareCell& b) { return same_cell(a, b); });
    if (it == prediction.end()) {
      ++m.unmatched;
      continue;
    }
    m.reference.push_back(a);
    m.prediction.push_back(*it);
  }
  if (m.reference.empty()) {
    throw ConfigError("prediction", "the two maps share no cell (gravity, Fr and angle must agree to 1e-6): run the "
                                    "prediction on the reference's grid and gravities");
  }
  std::vector<double> gravities;
  for (const CompareCell& c : m.reference) {
    if (std::none_of(gravities.begin(), gravities.end(), [&](double g) { return same_axis_value(g, c.gravity_mps2); })) {
      gravities.push_back(c.gravity_mps2);
    }
  }
  m.summary["cells_matched"] = m.reference.size();
  m.summary["reference_cells_without_prediction"] = m.unmatched;
  m.summary["all"] = summarise(m, -1.0);
  m.summary["gravities"] = nlohmann::json::array();
  for (double g : gravities) {
    nlohmann::json s = summarise(m, g);
    s["gravity_mps2"] = g;
    m.summary["gravities"].push_back(s);
  }
  return m;
}

}  // namespace drft
