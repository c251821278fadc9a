#include "drft/solver/medium.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"

namespace drft {
namespace {

FourierCoefficients read_coefficients(ConfigReader& alpha) {
  const Json* raw = alpha.raw("coefficients");
  if (!raw) return FourierCoefficients::li2013_generic();
  if (raw->is_string()) {
    if (raw->get<std::string>() == "li2013_generic") return FourierCoefficients::li2013_generic();
    alpha.fail("coefficients", "unknown coefficient set; valid: li2013_generic, or an object {\"A00\": ...}");
  }
  ConfigReader c(*raw, alpha.path_of("coefficients"));
  FourierCoefficients out;
  for (int n = 0; n <= 1; ++n) {
    for (int m = -1; m <= 1; ++m) {
      const int i = FourierCoefficients::index(m, n);
      out.A[i] = c.number(FourierCoefficients::name('A', m, n), 0.0);
      out.B[i] = c.number(FourierCoefficients::name('B', m, n), 0.0);
      out.C[i] = c.number(FourierCoefficients::name('C', m, n), 0.0);
      out.D[i] = c.number(FourierCoefficients::name('D', m, n), 0.0);
    }
  }
  c.finish();
  return out;
}

std::vector<double> read_axis_deg(ConfigReader& r, const std::string& key) {
  const Json* raw = r.raw(key);
  if (!raw) r.fail(key, "required array of angles [deg] is missing");
  if (!raw->is_array() || raw->size() < 2) r.fail(key, "must be an array of at least 2 angles [deg]");
  std::vector<double> out;
  for (std::size_t i = 0; i < raw->size(); ++i) {
    const std::string p = r.path_of(key) + "[" + std::to_string(i) + "]";
    const double v = ConfigReader::check_number((*raw)[i], p, Range::closed(-90, 90, "deg"));
    if (!out.empty() && deg_to_rad(v) <= out.back()) {
      throw ConfigError(p, p + " = " + json_brief((*raw)[i]) + ": angles must be strictly increasing");
    }
    out.push_back(deg_to_rad(v));
  }
  if (std::fabs(out.front() + kPi / 2) > 1e-9 || std::fabs(out.back() - kPi / 2) > 1e-9) {
    r.fail(key, "must span [-90, 90] deg");
  }
  return out;
}

std::vector<double> read_grid(ConfigReader& r, const std::string& key, std::size_t nb, std::size_t ng) {
  const Json* raw = r.raw(key);
  const std::string rule = "must be an array of " + std::to_string(nb) + " rows (beta) of " +
                           std::to_string(ng) + " numbers (gamma) [kg/m^3]";
  if (!raw || !raw->is_array() || raw->size() != nb) r.fail(key, rule);
  std::vector<double> out;
  out.reserve(nb * ng);
  for (std::size_t i = 0; i < nb; ++i) {
    const Json& row = (*raw)[i];
    const std::string rp = r.path_of(key) + "[" + std::to_string(i) + "]";
    if (!row.is_array() || row.size() != ng) throw ConfigError(rp, rp + ": " + rule);
    for (std::size_t j = 0; j < ng; ++j) {
      out.push_back(ConfigReader::check_number(row[j], rp + "[" + std::to_string(j) + "]", Range::any("kg/m^3")));
    }
  }
  return out;
}

AlphaModel read_alpha(ConfigReader& alpha) {
  const std::string model = alpha.choice("model", "fourier", {"fourier", "table"});
  if (model == "fourier") {
    const double zeta0 = alpha.require_number("zeta0_kgpm3", Range::positive("kg/m^3"));
    const FourierCoefficients c = read_coefficients(alpha);
    alpha.finish();
    return AlphaModel::fourier(zeta0, c);
  }
  auto beta = read_axis_deg(alpha, "beta_deg");
  auto gamma = read_axis_deg(alpha, "gamma_deg");
  auto ax = read_grid(alpha, "alpha0_x_kgpm3", beta.size(), gamma.size());
  auto az = read_grid(alpha, "alpha0_z_kgpm3", beta.size(), gamma.size());
  const bool bicubic = alpha.choice("interpolation", "bilinear", {"bilinear", "bicubic"}) == "bicubic";
  alpha.finish();
  if (bicubic && (beta.size() < 4 || gamma.size() < 4)) {
    throw ConfigError(alpha.path_of("interpolation"),
                      alpha.path_of("interpolation") + " = \"bicubic\": needs at least 4 angles per axis");
  }
  auto table = std::make_shared<const AlphaTable>(std::move(beta), std::move(gamma), std::move(ax),
                                                  std::move(az), bicubic);
  if (!(table->eval(0.0, kPi / 2).z > 0)) {
    throw ConfigError(alpha.path_of("alpha0_z_kgpm3"),
                      alpha.path_of("alpha0_z_kgpm3") + ": alpha0_z(0, 90 deg) must be > 0 (a plate pushed down must feel lift)");
  }
  return AlphaModel::table(std::move(table));
}

}  // namespace

const char* to_string(ProjectileConvention c) {
  return c == ProjectileConvention::SphereMonolayer ? "sphere_monolayer" : "per_metre";
}

std::optional<ProjectileConvention> projectile_convention_from_string(const std::string& s) {
  if (s == "per_metre") return ProjectileConvention::PerMetre;
  if (s == "sphere_monolayer") return ProjectileConvention::SphereMonolayer;
  return std::nullopt;
}

double projectile_mass(ProjectileConvention c, double radius_m, double density_kgpm3) {
  const double disc = kPi * radius_m * radius_m * density_kgpm3;
  return c == ProjectileConvention::SphereMonolayer ? 4.0 / 3.0 * radius_m * disc : disc;
}

double convert_projectile_mass(double mass, ProjectileConvention from, ProjectileConvention to, double radius_m) {
  if (from == to) return mass;
  return to == ProjectileConvention::SphereMonolayer ? 4.0 / 3.0 * radius_m * mass : 0.75 * mass / radius_m;
}

Medium read_medium(ConfigReader& r) {
  Medium m;
  m.name = r.string("name", "unnamed");
  r.string("description", "");
  m.projectile_convention =
      r.choice("projectile_convention", "per_metre", {"per_metre", "sphere_monolayer"}) == "sphere_monolayer"
          ? ProjectileConvention::SphereMonolayer
          : ProjectileConvention::PerMetre;
  ConfigReader alpha = r.object("alpha");
  m.alpha = read_alpha(alpha);
  m.lambda = r.number("lambda", 1.0, Range::non_negative());
  if (auto ls = r.optional_object("lambda_speed")) {
    // Above 1 the force lambda(u) rho v_n^2 ~ u^(2 - p) would have an unbounded slope at v_n = 0.
    m.lambda_exponent = ls->require_number("exponent", Range::closed(0.0, 1.0));
    m.lambda_reference_froude = ls->number("reference_froude", 1.0, Range::open(0.0, 1000.0));
    ls->finish();
  }
  m.bulk_density_kgpm3 = r.require_number("bulk_density_kgpm3", Range::positive("kg/m^3"));
  if (const Json* p = r.raw("provenance")) m.provenance = *p;
  r.finish();
  return m;
}

Medium load_medium_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file, file + ": cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(file, file + ": read error");
  const std::string bytes = ss.str();
  const Json j = parse_json_text(bytes, file);  // the hash below is of exactly the bytes parsed
  ConfigReader r(j, "");
  try {
    Medium m = read_medium(r);
    m.source = file;
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(file, ec);
    m.file = FileProvenance{file, (ec ? std::filesystem::path(file) : abs).lexically_normal().string(),
                            fnv1a64_hex(bytes)};
    return m;
  } catch (const ConfigError& e) {
    throw ConfigError(file, file + ": " + e.what());
  }
}

namespace {

// The project's data folder (DRFT_DATA_DIR in the environment, else the build's source tree).
std::filesystem::path data_dir() {
  const char* env = std::getenv("DRFT_DATA_DIR");
  return env ? std::filesystem::path(env) : std::filesystem::path(DRFT_DEFAULT_DATA_DIR);
}

// "; media in DIR: a, b, c" (the names a config may give), or "" when the folder cannot be listed.
std::string shipped_media_list() {
  std::error_code ec;
  const std::filesystem::path dir = data_dir() / "media";
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  }
  if (ec || names.empty()) return "";
  std::sort(names.begin(), names.end());
  std::string out = "; media in " + dir.lexically_normal().string() + ":";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : " ") + names[i];
  return out;
}

}  // namespace

Medium resolve_medium(const Json& value, const std::string& json_path, const std::string& config_dir) {
  namespace fs = std::filesystem;
  if (value.is_object()) {
    ConfigReader r(value, json_path);
    return read_medium(r);
  }
  if (!value.is_string()) {
    throw ConfigError(json_path, json_path + " = " + json_brief(value) +
                                     ": must be a medium file path or an inline medium object");
  }
  const std::string name = value.get<std::string>();
  std::vector<fs::path> candidates;
  const fs::path p(name);
  if (p.is_absolute()) {
    candidates.push_back(p);
  } else {
    candidates.push_back(fs::path(config_dir) / p);
    candidates.push_back(p);
    candidates.push_back(fs::path(config_dir) / ".." / "media" / p);
    candidates.push_back(fs::path(config_dir) / ".." / "media" / (name + ".json"));
    const fs::path data = data_dir();
    candidates.push_back(data / "media" / p);
    candidates.push_back(data / "media" / (name + ".json"));
  }
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) {
      Medium m = load_medium_file(c.lexically_normal().string());
      m.file->path_given = name;
      return m;
    }
  }
  throw ConfigError(json_path, json_path + " = \"" + name + "\": medium file not found (looked relative to " +
                                   (config_dir.empty() ? std::string(".") : config_dir) +
                                   ", the working directory and data/media)" + shipped_media_list());
}

Json medium_to_json(const Medium& m) {
  Json alpha;
  if (m.alpha.kind() == AlphaKind::Fourier) {
    alpha["model"] = "fourier";
    alpha["zeta0_kgpm3"] = m.alpha.zeta0();
    Json c = Json::object();
    const auto& k = m.alpha.coefficients();
    for (int n = 0; n <= 1; ++n) {
      for (int mm = -1; mm <= 1; ++mm) {
        const int i = FourierCoefficients::index(mm, n);
        if (k.A[i] != 0) c[FourierCoefficients::name('A', mm, n)] = k.A[i];
        if (k.B[i] != 0) c[FourierCoefficients::name('B', mm, n)] = k.B[i];
        if (k.C[i] != 0) c[FourierCoefficients::name('C', mm, n)] = k.C[i];
        if (k.D[i] != 0) c[FourierCoefficients::name('D', mm, n)] = k.D[i];
      }
    }
    alpha["coefficients"] = c;
  } else {
    const AlphaTable& t = *m.alpha.table_data();
    alpha["model"] = "table";
    Json b = Json::array(), g = Json::array(), ax = Json::array(), az = Json::array();
    for (double v : t.beta()) b.push_back(rad_to_deg(v));
    for (double v : t.gamma()) g.push_back(rad_to_deg(v));
    for (std::size_t i = 0; i < t.beta().size(); ++i) {
      Json rx = Json::array(), rz = Json::array();
      for (std::size_t j = 0; j < t.gamma().size(); ++j) {
        rx.push_back(t.alpha0_x()[i * t.gamma().size() + j]);
        rz.push_back(t.alpha0_z()[i * t.gamma().size() + j]);
      }
      ax.push_back(rx);
      az.push_back(rz);
    }
    alpha["beta_deg"] = b;
    alpha["gamma_deg"] = g;
    alpha["alpha0_x_kgpm3"] = ax;
    alpha["alpha0_z_kgpm3"] = az;
    alpha["interpolation"] = t.bicubic() ? "bicubic" : "bilinear";
  }
  Json out = {{"name", m.name},
          {"projectile_convention", to_string(m.projectile_convention)},
          {"alpha", alpha},
          {"lambda", m.lambda},
          {"bulk_density_kgpm3", m.bulk_density_kgpm3},
          {"provenance", m.provenance}};
  if (m.lambda_exponent != 0.0) {
    out["lambda_speed"] = {{"exponent", m.lambda_exponent}, {"reference_froude", m.lambda_reference_froude}};
  }
  return out;
}

Json medium_file_json(const Medium& m) { return m.file ? to_json(*m.file) : Json(nullptr); }

}  // namespace drft
