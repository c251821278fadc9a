#include "drft/campaign/map_stats.hpp"

#include <cmath>
#include <limits>

namespace drft {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void edge_transitions(const std::vector<double>& axis, const std::vector<CellCode>& line,
                      std::vector<EdgeTransition>& out) {
  for (std::size_t k = 1; k < line.size(); ++k) {
    if (line[k] == line[k - 1]) continue;
    out.push_back({0.5 * (axis[k - 1] + axis[k]), axis[k - 1], axis[k], line[k - 1], line[k]});
  }
}

// First transition away from `from` when the edge starts with it.
std::optional<EdgeTransition> first_exit(const std::vector<EdgeTransition>& edge, CellCode start, CellCode from) {
  if (start != from || edge.empty()) return std::nullopt;
  return edge.front();
}

GravityStats gravity_stats(const MapGrid& grid, const std::vector<CellCode>& codes, std::size_t g) {
  GravityStats s;
  s.gravity_mps2 = grid.gravities()[g];
  const std::size_t na = grid.n_angle(), nf = grid.n_froude();
  std::array<double, 3> sum_fr{}, sum_angle{};
  for (std::size_t j = 0; j < na; ++j) {
    for (std::size_t i = 0; i < nf; ++i) {
      const CellCode c = codes[grid.index(g, j, i)];
      if (c == CellCode::Unknown) continue;
      const auto k = static_cast<std::size_t>(c);
      ++s.counts[k];
      if (k < 3) sum_fr[k] += grid.froude()[i], sum_angle[k] += grid.angle_deg()[j];
    }
  }
  const double cells = static_cast<double>(grid.cells_per_gravity());
  for (std::size_t k = 0; k < s.counts.size(); ++k) s.fractions[k] = static_cast<double>(s.counts[k]) / cells;
  const double ric = static_cast<double>(s.counts[0]), roll = static_cast<double>(s.counts[1]);
  s.roll_out_to_ricochet = ric > 0 ? roll / ric : kNaN;
  s.roll_out_share = ric + roll > 0 ? roll / (ric + roll) : kNaN;
  for (std::size_t k = 0; k < 3; ++k) {
    if (s.counts[k] == 0) continue;
    const double n = static_cast<double>(s.counts[k]);
    s.centroids[k] = RegionCentroid{sum_fr[k] / n, sum_angle[k] / n};
  }
  std::vector<CellCode> bottom(nf), right(na);
  for (std::size_t i = 0; i < nf; ++i) bottom[i] = codes[grid.index(g, 0, i)];
  for (std::size_t j = 0; j < na; ++j) right[j] = codes[grid.index(g, j, nf - 1)];
  edge_transitions(grid.froude(), bottom, s.along_min_angle);
  edge_transitions(grid.angle_deg(), right, s.along_max_froude);
  s.full_stop_end_at_min_angle = first_exit(s.along_min_angle, bottom.front(), CellCode::FullStop);
  s.ricochet_end_at_max_froude = first_exit(s.along_max_froude, right.front(), CellCode::Ricochet);
  return s;
}

double agreement(const MapGrid& grid, const std::vector<CellCode>& codes, std::size_t a, std::size_t b) {
  const std::size_t per = grid.cells_per_gravity();
  std::size_t same = 0;
  for (std::size_t k = 0; k < per; ++k) same += codes[a * per + k] == codes[b * per + k] ? 1 : 0;
  return per > 0 ? static_cast<double>(same) / static_cast<double>(per) : 1.0;
}

double agreement_all(const MapGrid& grid, const std::vector<CellCode>& codes) {
  const std::size_t per = grid.cells_per_gravity();
  std::size_t same = 0;
  for (std::size_t k = 0; k < per; ++k) {
    bool eq = true;
    for (std::size_t g = 1; g < grid.n_gravity() && eq; ++g) eq = codes[g * per + k] == codes[k];
    same += eq ? 1 : 0;
  }
  return per > 0 ? static_cast<double>(same) / static_cast<double>(per) : 1.0;
}

nlohmann::json transition_json(const EdgeTransition& t) {
  return {{"at", t.at}, {"between", {t.lo, t.hi}}, {"from", cell_code_name(t.from)}, {"to", cell_code_name(t.to)}};
}

nlohmann::json optional_transition(const std::optional<EdgeTransition>& t) {
  return t ? transition_json(*t) : nlohmann::json(nullptr);
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

MapStats compute_map_stats(const MapGrid& grid, const std::vector<CellCode>& codes) {
  MapStats s;
  const std::size_t ng = grid.n_gravity();
  for (std::size_t g = 0; g < ng; ++g) s.gravities.push_back(gravity_stats(grid, codes, g));
  s.agreement.assign(ng, std::vector<double>(ng, 1.0));
  for (std::size_t a = 0; a < ng; ++a) {
    for (std::size_t b = a + 1; b < ng; ++b) s.agreement[a][b] = s.agreement[b][a] = agreement(grid, codes, a, b);
  }
  s.agreement_all = agreement_all(grid, codes);
  return s;
}

nlohmann::json map_stats_to_json(const MapStats& stats, const std::vector<std::string>& labels) {
  nlohmann::json gravities = nlohmann::json::array();
  for (std::size_t g = 0; g < stats.gravities.size(); ++g) {
    const GravityStats& s = stats.gravities[g];
    nlohmann::json counts, fractions, centroids;
    for (int k = 0; k < kCellCodeCount; ++k) {
      const std::string name = cell_code_name(static_cast<CellCode>(k));
      counts[name] = s.counts[static_cast<std::size_t>(k)];
      fractions[name] = s.fractions[static_cast<std::size_t>(k)];
    }
    for (int k = 0; k < 3; ++k) {
      const auto& c = s.centroids[static_cast<std::size_t>(k)];
      centroids[cell_code_name(static_cast<CellCode>(k))] =
          c ? nlohmann::json{{"froude", c->froude}, {"angle_deg", c->angle_deg}} : nlohmann::json(nullptr);
    }
    nlohmann::json along_min = nlohmann::json::array(), along_max = nlohmann::json::array();
    for (const auto& t : s.along_min_angle) along_min.push_back(transition_json(t));
    for (const auto& t : s.along_max_froude) along_max.push_back(transition_json(t));
    gravities.push_back(
        {{"gravity_mps2", s.gravity_mps2},
         {"label", g < labels.size() ? labels[g] : ""},
         {"counts", counts},
         {"area_fractions", fractions},
         {"roll_out_to_ricochet_area_ratio", number_or_null(s.roll_out_to_ricochet)},
         {"roll_out_share_of_roll_out_and_ricochet", number_or_null(s.roll_out_share)},
         {"intercepts",
          {{"full_stop_end_at_min_angle_froude", optional_transition(s.full_stop_end_at_min_angle)},
           {"ricochet_end_at_max_froude_angle_deg", optional_transition(s.ricochet_end_at_max_froude)},
           {"transitions_along_min_angle", along_min},
           {"transitions_along_max_froude", along_max}}},
         {"centroids", centroids}});
  }
  nlohmann::json pairs = nlohmann::json::array();
  for (std::size_t a = 0; a < stats.agreement.size(); ++a) {
    for (std::size_t b = a + 1; b < stats.agreement.size(); ++b) {
      pairs.push_back({{"a", a}, {"b", b}, {"agreement", stats.agreement[a][b]}});
    }
  }
  return {{"gravities", gravities},
          {"cross_gravity_agreement", {{"all", stats.agreement_all}, {"pairs", pairs}}}};
}

}  // namespace drft
