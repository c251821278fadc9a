// drft plot RUN_DIR... -o FILE.png|FILE.svg [--title TEXT]
// The trajectories of `drft run` / `drft dem impact` output directories overlaid in Froude-scaled
// space: the path in (x/R, z/R) and the centre depth against t / sqrt(R/g), one series per run,
// labelled with the run's gravity (docs/maps.md, "Trajectory figures").
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "trajectory_plot.hpp"

namespace drft::cli {

namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::vector<std::string> dirs;
  std::vector<std::string> labels;  // one per run directory; empty: from the runs
  std::string out;
  std::string title = "Trajectories in Froude-scaled space";
  bool quiet = false;
};

PictureFormat format_of(const std::string& out) {
  std::string ext = fs::path(out).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return PictureFormat::Png;
  if (ext == ".svg") return PictureFormat::Svg;
  throw ConfigError("-o", "-o " + out + ": unsupported picture format \"" + ext + "\" (the name must end in .png or .svg)");
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  for (std::string x; std::getline(s, x, ',');) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name, const std::string& file) {
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == name) return k;
  }
  throw ConfigError(file, file + ": no column " + name +
                              " (a trajectory.csv of drft run or drft dem impact has t_scaled, x_over_radius, z_over_radius)");
}

double field_number(const std::string& text, const std::string& file, std::size_t line) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    throw ConfigError(file, file + ": line " + std::to_string(line) + ": \"" + text + "\" is not a finite number");
  }
  return v;
}

// The scaled path of a trajectory.csv; every row must be complete and numeric.
dem::ScaledPath read_trajectory(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file, file + ": cannot read (no trajectory.csv: is this a drft run output directory?)");
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(file, file + ": empty file (expected a header line)");
  const std::vector<std::string> header = split_fields(line);
  const std::size_t it = column(header, "t_scaled", file), ix = column(header, "x_over_radius", file),
                    iz = column(header, "z_over_radius", file);
  dem::ScaledPath p;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split_fields(line);
    if (f.size() != header.size()) {
      throw ConfigError(file, file + ": line " + std::to_string(n) + ": " + std::to_string(f.size()) +
                                  " fields, the header has " + std::to_string(header.size()));
    }
    p.t_scaled.push_back(field_number(f[it], file, n));
    p.x_over_radius.push_back(field_number(f[ix], file, n));
    p.z_over_radius.push_back(field_number(f[iz], file, n));
  }
  if (p.t_scaled.empty()) throw ConfigError(file, file + ": no data rows (was the run written with output.trajectory false?)");
  return p;
}

std::string dir_name(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

// "earth (g 9.81 m/s^2)" from summary.json's inputs.gravity_mps2; the directory name for a gravity that is
// not a preset, or alone when there is no summary.json.
std::string series_label(const std::string& dir) {
  const std::string file = (fs::path(dir) / "summary.json").string();
  if (!fs::exists(file)) return dir_name(dir);
  const Json j = load_json_file(file);
  const Json* g = j.contains("inputs") && j["inputs"].is_object() && j["inputs"].contains("gravity_mps2")
                      ? &j["inputs"]["gravity_mps2"] : nullptr;
  if (g == nullptr || !g->is_number()) {
    throw ConfigError(file, file + ": inputs.gravity_mps2 missing or not a number (not a drft run summary?)");
  }
  const std::string name = gravity_name(g->get<double>());
  char buf[64];
  std::snprintf(buf, sizeof buf, " (g %.4g m/s^2)", g->get<double>());
  return (name.empty() ? dir_name(dir) : name) + buf;
}

TrajectorySeries read_run(const std::string& dir) {
  if (!fs::is_directory(dir)) throw ConfigError(dir, dir + ": no such directory (give output directories of drft run)");
  return {series_label(dir), read_trajectory((fs::path(dir) / "trajectory.csv").string())};
}

int run_plot(const PlotOptions& o) {
  const PictureFormat format = format_of(o.out);
  std::vector<TrajectorySeries> series;
  if (!o.labels.empty() && o.labels.size() != o.dirs.size()) {
    throw ConfigError("--label", "--label: " + std::to_string(o.labels.size()) + " labels for " +
                                     std::to_string(o.dirs.size()) + " run directories (give one per directory, or none)");
  }
  for (const std::string& d : o.dirs) series.push_back(read_run(d));
  std::vector<std::string> names;
  for (const std::string& d : o.dirs) names.push_back(dir_name(d));
  label_series(series, names, o.labels);
  std::vector<TrajectoryPanel> panels(2);
  panels[0] = {"path (x/R, z/R)", series, PanelKind::Path};
  panels[1] = {"depth against scaled time", series, PanelKind::DepthTime};
  write_trajectory_picture(o.out, format, o.title, panels, 2);
  if (!o.quiet) std::printf("plot: wrote %s (%zu runs)\n", o.out.c_str(), series.size());
  return kExitOk;
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Overlaid trajectories of run directories in (x/R, z/R) and depth against scaled time (PNG or SVG)");
  cmd->footer(
      "Example (the Froude collapse across gravity):\n"
      "  drft run data/configs/paper_example.json -o out/earth\n"
      "  drft run data/configs/paper_example.json -o out/moon --set gravity=moon\n"
      "  drft run data/configs/paper_example.json -o out/bennu --set gravity=bennu\n"
      "  drft plot out/earth out/moon out/bennu -o collapse.png\n"
      "Exit status: 0 picture written, 2 bad usage, a missing directory or a missing / malformed trajectory.csv.");
  cmd->add_option("RUN_DIR", opts->dirs, "Output directories of drft run or drft dem impact (trajectory.csv)")->required();
  cmd->add_option("-o,--out", opts->out, "Picture to write: FILE.png or FILE.svg")->required();
  cmd->add_option("--title", opts->title, "Heading of the picture");
  cmd->add_option("--label", opts->labels,
                  "Legend entry of each run, in the order of the directories (default: the gravity, with the "
                  "directory name when two runs share a gravity); repeatable");
  cmd->add_flag("-q,--quiet", opts->quiet, "No summary line");
  cmd->callback([opts, &exit_code]() { exit_code = guarded([&] { return run_plot(*opts); }); });
}

}  // namespace drft::cli
