// The beds of a DEM map: the Earth bed and its re-gravitated copies, cached.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

#include "drft/campaign/map_checkpoint.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/config_reader.hpp"
#include "drft/common/file_provenance.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/dem_map.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A cached bed whose sidecar records `fingerprint`, or nothing.
std::optional<Bed> cached(const std::string& bed_file, const std::string& fingerprint, nlohmann::json& note) {
  const std::string side = bed_file + ".json";
  if (!std::filesystem::exists(bed_file) || !std::filesystem::exists(side)) return std::nullopt;
  try {
    note = nlohmann::json::parse(file_text(side));
    if (note.value("fingerprint", "") != fingerprint) return std::nullopt;
    return load_bed(bed_file);
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable cache: build again
  }
}

void store(const Bed& bed, const std::string& bed_file, const std::string& fingerprint, nlohmann::json note) {
  save_bed(bed, bed_file);
  note["fingerprint"] = fingerprint;
  write_file_atomic(bed_file + ".json", note.dump(2) + "\n");
}

// A re-gravitation relax is stored every kRelaxStageS of simulated time in FILE.stage, so that a
// killed run resumes it (bit-identically: settle_bed's stages). Relaxes shorter than one stage (Earth
// to Moon takes about 3 s) never stage. [s]
constexpr double kRelaxStageS = 20.0;

// The stored stage of a relax with this fingerprint: the bed and where it was, or nothing.
std::optional<std::pair<Bed, SettleStages>> stored_stage(const std::string& stage_file, const std::string& fingerprint) {
  if (!std::filesystem::exists(stage_file)) return std::nullopt;
  try {
    Bed bed = load_bed(stage_file);
    const nlohmann::json st = bed.info.value("relax_stage", nlohmann::json::object());
    if (st.value("fingerprint", "") != fingerprint) return std::nullopt;
    SettleStages stages;
    stages.resumed_time_s = st.at("time_s").get<double>();
    stages.resumed_steps = st.at("steps").get<std::int64_t>();
    bed.info.erase("relax_stage");
    return std::make_pair(std::move(bed), stages);
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable stage: relax from the start
  }
}

// Relax `bed` to gravity gv, in stages stored in stage_file, resuming a stored stage.
SettleReport staged_relax(Bed& bed, const ContactLaw& law, double gv, const DemMapSpec& spec,
                          const std::string& stage_file, const std::string& fingerprint, const ProgressFn& progress) {
  SettleStages stages;
  if (auto st = stored_stage(stage_file, fingerprint)) {
    bed = std::move(st->first);
    stages = st->second;
  }
  stages.stage_s = kRelaxStageS;
  stages.on_stage = [&](const Bed& b, const SettleReport& rep) {
    Bed copy = b;
    copy.info["relax_stage"] = {{"fingerprint", fingerprint}, {"time_s", rep.time_s}, {"steps", rep.steps},
                                {"ke_per_grain_over_mgd", rep.ke_per_grain_over_mgd}};
    save_bed(copy, stage_file);
  };
  const TimeStepChoice ts = choose_time_step(law, bed.grains, 0.1, 0.0);
  const SettleReport rep = regravitate_bed(bed, law, gv, spec.relax, ts.dt_s, progress, stages);
  std::error_code ec;
  std::filesystem::remove(stage_file, ec);
  return rep;
}

struct Base {
  Bed bed;
  std::string fingerprint;
  nlohmann::json info;
};

Base base_bed(const DemMapSpec& spec, const std::string& dir, const PhaseProgressFn& progress) {
  Base b;
  if (!spec.bed_path.empty()) {
    b.bed = load_bed(spec.bed_path);
    b.fingerprint = map_fingerprint(file_text(spec.bed_path));
    b.info = {{"source", spec.bed_path}, {"bed_file", to_json(file_provenance(spec.bed_path_given, spec.bed_path))}};
    return b;
  }
  const std::string cfg_dir = std::filesystem::path(spec.bed_config_path).parent_path().string();
  const BedJob job = read_bed_job(load_json_file(spec.bed_config_path), cfg_dir);
  b.fingerprint = map_fingerprint(job.resolved.dump());
  const std::string file = dir + "/base.bed";
  nlohmann::json note;
  if (auto c = cached(file, b.fingerprint, note)) {
    b.bed = std::move(*c);
    b.info = {{"source", spec.bed_config_path},
              {"bed_config_file", to_json(file_provenance(spec.bed_path_given, spec.bed_config_path))},
              {"cached", file},
              {"settle", note.value("settle", nlohmann::json())}};
    return b;
  }
  const BedJobResult made = run_bed_job(job, make_contact_law(job.contact), progress);
  b.bed = made.bed;
  b.info = {{"source", spec.bed_config_path},
            {"bed_config_file", to_json(file_provenance(spec.bed_path_given, spec.bed_config_path))},
            {"built", file},
            {"settle", settle_json(made.settle)}};
  store(b.bed, file, b.fingerprint, {{"settle", settle_json(made.settle)}, {"config", job.resolved}});
  return b;
}

std::string bed_name(const DemMapSpec& spec, std::size_t g) {
  if (!spec.gravity_labels[g].empty()) return spec.gravity_labels[g];
  char buf[32];
  std::snprintf(buf, sizeof buf, "g%.6g", spec.gravities_mps2[g]);
  return buf;
}

}  // namespace

GravityBeds prepare_gravity_beds(const DemMapSpec& spec, const std::string& dir, std::vector<std::string>& warnings,
                                 const PhaseProgressFn& progress) {
  ensure_directory(dir);
  Base base = base_bed(spec, dir, progress);
  const nlohmann::json law_json = to_json(spec.contact);
  if (base.bed.info.contains("contact") && base.bed.info["contact"] != law_json) {
    warnings.push_back("the bed was settled with another contact law than the map's `contact` (bed: " +
                       base.bed.info["contact"].dump() + "); it will relax to the map's law at every impact");
  }
  const ContactLaw law = make_contact_law(spec.contact);
  auto shared_base = std::make_shared<const Bed>(base.bed);
  GravityBeds out;
  for (std::size_t g = 0; g < spec.gravities_mps2.size(); ++g) {
    const double gv = spec.gravities_mps2[g];
    nlohmann::json info = base.info;
    info["gravity_mps2"] = gv;
    if (std::fabs(gv - base.bed.gravity_mps2) <= 1e-12 * gv) {
      out.beds.push_back(shared_base);
    } else {
      const std::string file = dir + "/" + bed_name(spec, g) + ".bed";
      // A ramped depressurisation is another procedure than the sudden switch: its own fingerprint
      // (the sudden one keeps the fingerprint of the beds made before the ramp existed).
      const bool ramp = needs_gravity_ramp(base.bed, law, gv, choose_time_step(law, base.bed.grains, 0.1, 0.0).dt_s);
      const std::string fp = map_fingerprint(base.fingerprint + law_json.dump() + to_json(spec.relax).dump() +
                                             std::to_string(gv) + (ramp ? "+depressurise-ramp" : ""));
      nlohmann::json note;
      if (auto c = cached(file, fp, note)) {
        out.beds.push_back(std::make_shared<const Bed>(std::move(*c)));
        info["regravitated"] = {{"cached", file}, {"relax", note.value("relax", nlohmann::json())}};
      } else {
        Bed bed = base.bed;
        const SettleReport rep = staged_relax(bed, law, gv, spec, file + ".stage", fp, [&](double done, double total) {
          if (progress) progress("relax", done, total);
        });
        if (!rep.converged) {
          warnings.push_back("the bed at " + bed_name(spec, g) +
                             " did not reach the kinetic-energy threshold of relax within relax.max_time_s");
        }
        store(bed, file, fp, {{"relax", settle_json(rep)}});
        info["regravitated"] = {{"built", file}, {"relax", settle_json(rep)}};
        out.beds.push_back(std::make_shared<const Bed>(std::move(bed)));
      }
    }
    const Bed& b = *out.beds.back();
    info["grains"] = b.grains.size();
    info["packing_fraction"] = packing_fraction(b, 3.0 * 2.0 * b.grains.mean_radius());
    info["mass_model"] = to_string(b.mass_model);
    info["thickness_m"] = b.thickness_m;
    out.info.push_back(info);
  }
  return out;
}

}  // namespace drft::dem
