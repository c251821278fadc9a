// Running a `drft dem bed` job (deposit or import, settle, optional re-gravitation), shared by
// the `dem bed` command and by DEM maps that build their bed from a bed config.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "drft/dem/bed.hpp"
#include "drft/dem/dem_config.hpp"

namespace drft::dem {

struct BedJobResult {
  Bed bed;                                  // normalised (surface at z = 0), contact law in bed.info
  SettleReport settle;
  std::optional<SettleReport> regravitate;
};

// `progress(phase, done, total)`: "settle" then "relax".
using PhaseProgressFn = std::function<void(const char* phase, double done, double total)>;

BedJobResult run_bed_job(const BedJob& job, const ContactLaw& law, const PhaseProgressFn& progress = nullptr);

// The summary.json form of a settle or relax report.
nlohmann::json settle_json(const SettleReport& report);

}  // namespace drft::dem
