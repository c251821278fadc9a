#include "drft/dem/bed_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::dem {

namespace {

[[noreturn]] void bad_file(const std::string& path, int line, const std::string& what) {
  const std::string where = line > 0 ? path + ":" + std::to_string(line) : path;
  throw ConfigError(path, where + ": " + what);
}

std::string fmt17(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct LineReader {
  std::ifstream in;
  std::string path;
  int line = 0;
  bool next(std::string& s) {
    while (std::getline(in, s)) {
      ++line;
      if (!s.empty() && s.back() == '\r') s.pop_back();
      return true;
    }
    return false;
  }
};

std::size_t read_count(LineReader& r, const std::string& keyword) {
  std::string s;
  if (!r.next(s)) bad_file(r.path, r.line, "expected \"" + keyword + " N\", found end of file");
  std::istringstream ss(s);
  std::string k;
  long long n = -1;
  if (!(ss >> k >> n) || k != keyword || n < 0) bad_file(r.path, r.line, "expected \"" + keyword + " N\"");
  return static_cast<std::size_t>(n);
}

}  // namespace

void save_bed(const Bed& bed, const std::string& path) {
  nlohmann::json h = {{"gravity_mps2", bed.gravity_mps2},
                      {"surface_z_m", bed.surface_z_m},
                      {"mass_model", to_string(bed.mass_model)},
                      {"thickness_m", bed.thickness_m},
                      {"density_kgpm3", bed.density_kgpm3},
                      {"inertia_factor", bed.inertia_factor},
                      {"walls",
                       {{"has_floor", bed.walls.has_floor},
                        {"floor_z_m", bed.walls.floor_z_m},
                        {"has_sides", bed.walls.has_sides},
                        {"left_x_m", bed.walls.left_x_m},
                        {"right_x_m", bed.walls.right_x_m}}},
                      {"info", bed.info}};
  AtomicFile f(path);
  std::ostream& o = f.stream();
  o << "drft-dem-bed 1\n" << h.dump() << "\n";
  const Particles& p = bed.grains;
  o << "grains " << p.size() << "\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    o << i << ' ' << fmt17(p.x_m[i]) << ' ' << fmt17(p.z_m[i]) << ' ' << fmt17(p.vx_mps[i]) << ' '
      << fmt17(p.vz_mps[i]) << ' ' << fmt17(p.omega_radps[i]) << ' ' << fmt17(p.phi_rad[i]) << ' '
      << fmt17(p.radius_m[i]) << '\n';
  }
  o << "pairs " << bed.contacts.pairs.size() << "\n";
  for (const auto& c : bed.contacts.pairs) {
    o << c.i << ' ' << c.j << ' ' << fmt17(c.xi_t_m) << ' ' << fmt17(c.xi_roll_m) << '\n';
  }
  o << "walls " << bed.contacts.walls.size() << "\n";
  for (const auto& c : bed.contacts.walls) {
    o << c.i << ' ' << c.wall << ' ' << fmt17(c.xi_t_m) << ' ' << fmt17(c.xi_roll_m) << '\n';
  }
  f.commit();
}

Bed load_bed(const std::string& path) {
  LineReader r{std::ifstream(path), path};
  if (!r.in) bad_file(path, 0, "cannot open bed file");
  std::string s;
  if (!r.next(s) || s.rfind("drft-dem-bed 1", 0) != 0) {
    bad_file(path, r.line, "not a drft bed file (first line must be \"drft-dem-bed 1\")");
  }
  if (!r.next(s)) bad_file(path, r.line, "missing header");
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(s);
  } catch (const std::exception& e) {
    bad_file(path, r.line, std::string("bad JSON header: ") + e.what());
  }
  Bed bed;
  try {
    bed.gravity_mps2 = h.at("gravity_mps2").get<double>();
    bed.surface_z_m = h.at("surface_z_m").get<double>();
    const std::string model = h.at("mass_model").get<std::string>();
    if (model != "slab" && model != "disc" && model != "sphere") {
      bad_file(path, 2, "bad header: mass_model \"" + model + "\" (expected slab, disc or sphere)");
    }
    bed.mass_model = parse_mass_model(model);
    // Beds written before the slab convention carry no thickness (disc and sphere: 1 m).
    bed.thickness_m = h.contains("thickness_m") ? h.at("thickness_m").get<double>() : 1.0;
    if (bed.mass_model == MassModel::Slab && !h.contains("thickness_m")) {
      bad_file(path, 2, "bad header: a slab bed needs thickness_m");
    }
    if (!(bed.thickness_m > 0.0 && bed.thickness_m < 1e3)) bad_file(path, 2, "bad header: thickness_m must be in (0, 1000) m");
    bed.density_kgpm3 = h.at("density_kgpm3").get<double>();
    bed.inertia_factor = h.at("inertia_factor").get<double>();
    const auto& w = h.at("walls");
    bed.walls.has_floor = w.at("has_floor").get<bool>();
    bed.walls.floor_z_m = w.at("floor_z_m").get<double>();
    bed.walls.has_sides = w.at("has_sides").get<bool>();
    bed.walls.left_x_m = w.at("left_x_m").get<double>();
    bed.walls.right_x_m = w.at("right_x_m").get<double>();
    if (h.contains("info")) bed.info = h.at("info");
  } catch (const nlohmann::json::exception& e) {
    bad_file(path, 2, std::string("bad header: ") + e.what());
  }
  const std::size_t n = read_count(r, "grains");
  // The count is untrusted until the lines are read: reserve a bounded amount (a count beyond the
  // file's grain lines ends in "unexpected end of file", not in a huge allocation).
  bed.grains.reserve(std::min<std::size_t>(n, std::size_t{1} << 20));
  for (std::size_t k = 0; k < n; ++k) {
    if (!r.next(s)) bad_file(path, r.line, "unexpected end of file in grains");
    std::istringstream ss(s);
    long long id = 0;
    double x, z, vx, vz, w, phi, rad;
    if (!(ss >> id >> x >> z >> vx >> vz >> w >> phi >> rad) || id != static_cast<long long>(k) || !(rad > 0.0)) {
      bad_file(path, r.line, "bad grain line (expected id x z vx vz omega phi radius, ids 0..N-1, radius > 0)");
    }
    const std::size_t i = bed.grains.add(x, z, rad, grain_mass(bed.mass_model, bed.density_kgpm3, rad, bed.thickness_m),
                                         bed.inertia_factor);
    bed.grains.vx_mps[i] = vx;
    bed.grains.vz_mps[i] = vz;
    bed.grains.omega_radps[i] = w;
    bed.grains.phi_rad[i] = phi;
  }
  const std::size_t m = read_count(r, "pairs");
  for (std::size_t k = 0; k < m; ++k) {
    PairHistory c;
    if (!r.next(s)) bad_file(path, r.line, "unexpected end of file in pairs");
    std::istringstream ss(s);
    if (!(ss >> c.i >> c.j >> c.xi_t_m >> c.xi_roll_m) || c.i < 0 || c.j < 0 ||
        static_cast<std::size_t>(std::max(c.i, c.j)) >= n) {
      bad_file(path, r.line, "bad pair line (expected i j xi_t xi_roll with valid ids)");
    }
    bed.contacts.pairs.push_back(c);
  }
  const std::size_t kw = read_count(r, "walls");
  for (std::size_t k = 0; k < kw; ++k) {
    WallHistory c;
    if (!r.next(s)) bad_file(path, r.line, "unexpected end of file in walls");
    std::istringstream ss(s);
    if (!(ss >> c.i >> c.wall >> c.xi_t_m >> c.xi_roll_m) || c.i < 0 ||
        static_cast<std::size_t>(c.i) >= n || c.wall < 0 || c.wall >= kWallCount) {
      bad_file(path, r.line, "bad wall line (expected i wall xi_t xi_roll)");
    }
    bed.contacts.walls.push_back(c);
  }
  return bed;
}

ImportFormat parse_import_format(const std::string& s) {
  if (s == "lammps_dump") return ImportFormat::LammpsDump;
  if (s == "lammps_data") return ImportFormat::LammpsData;
  if (s == "table") return ImportFormat::Table;
  if (s == "auto") return ImportFormat::Auto;
  throw ConfigError("import.format",
                    "import.format = \"" + s + "\": unknown choice; valid: auto, lammps_dump, lammps_data, table");
}

namespace {

struct RawGrain {
  long long id;
  double x, y, radius, vx = 0.0, vy = 0.0, wz = 0.0;
  double mass = -1.0;  // the dump's mass column (< 0: none)
};

// An atom id read as a number: a whole number that fits a long long, or the file is refused.
long long atom_id(const LineReader& r, double v) {
  if (!(std::fabs(v) < 9.0e18) || v != std::floor(v)) bad_file(r.path, r.line, "atom id must be a whole number");
  return static_cast<long long>(v);
}

std::vector<RawGrain> read_dump(LineReader& r) {
  std::vector<RawGrain> frame;
  std::string s;
  while (r.next(s)) {
    if (s.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      if (!r.next(s)) bad_file(r.path, r.line, "missing atom count");
      continue;
    }
    if (s.rfind("ITEM: ATOMS", 0) != 0) continue;
    std::istringstream hs(s.substr(11));
    std::vector<std::string> cols;
    for (std::string c; hs >> c;) cols.push_back(c);
    auto col = [&](std::initializer_list<const char*> names) {
      for (const char* nm : names) {
        const auto it = std::find(cols.begin(), cols.end(), nm);
        if (it != cols.end()) return static_cast<int>(it - cols.begin());
      }
      return -1;
    };
    const int cid = col({"id"}), cx = col({"x", "xu"}), cy = col({"y", "yu"});
    const int crad = col({"radius"}), cdia = col({"diameter"});
    const int cvx = col({"vx"}), cvy = col({"vy"}), cwz = col({"omegaz"}), cmass = col({"mass"});
    if (cid < 0 || cx < 0 || cy < 0 || (crad < 0 && cdia < 0)) {
      bad_file(r.path, r.line, "ITEM: ATOMS needs columns id, x (or xu), y (or yu) and radius (or diameter)");
    }
    frame.clear();
    while (r.in.peek() != EOF && r.in.peek() != 'I') {
      if (!r.next(s)) break;
      std::istringstream ss(s);
      std::vector<double> v;
      for (double d; ss >> d;) v.push_back(d);
      if (v.empty()) continue;
      if (v.size() < cols.size()) bad_file(r.path, r.line, "atom line has fewer columns than ITEM: ATOMS");
      RawGrain g{atom_id(r, v[static_cast<std::size_t>(cid)]), v[static_cast<std::size_t>(cx)],
                 v[static_cast<std::size_t>(cy)],
                 crad >= 0 ? v[static_cast<std::size_t>(crad)] : 0.5 * v[static_cast<std::size_t>(cdia)]};
      if (cvx >= 0) g.vx = v[static_cast<std::size_t>(cvx)];
      if (cvy >= 0) g.vy = v[static_cast<std::size_t>(cvy)];
      if (cwz >= 0) g.wz = v[static_cast<std::size_t>(cwz)];
      if (cmass >= 0) g.mass = v[static_cast<std::size_t>(cmass)];
      frame.push_back(g);
    }
  }
  return frame;
}

std::vector<RawGrain> read_data(LineReader& r) {
  std::vector<RawGrain> out;
  std::unordered_map<long long, std::size_t> index;
  std::string s, section;
  while (r.next(s)) {
    const auto hash = s.find('#');
    std::string body = s.substr(0, hash);
    std::istringstream ss(body);
    std::string first;
    if (!(ss >> first)) continue;
    if (first == "Atoms" || first == "Velocities" || first == "Masses" || first == "Bonds" ||
        first == "Pair" || first == "Angles") {
      section = first;
      if (first == "Atoms" && hash != std::string::npos && s.find("sphere", hash) == std::string::npos) {
        bad_file(r.path, r.line, "only atom_style sphere data files are supported (Atoms # sphere)");
      }
      continue;
    }
    std::istringstream ls(body);
    std::vector<double> v;
    for (double d; ls >> d;) v.push_back(d);
    if (section == "Atoms") {
      if (v.size() < 7) bad_file(r.path, r.line, "Atoms line needs: id type diameter density x y z");
      const long long id = atom_id(r, v[0]);
      index[id] = out.size();
      out.push_back({id, v[4], v[5], 0.5 * v[2]});
    } else if (section == "Velocities") {
      if (v.size() < 7) bad_file(r.path, r.line, "Velocities line needs: id vx vy vz wx wy wz");
      const auto it = index.find(atom_id(r, v[0]));
      if (it == index.end()) bad_file(r.path, r.line, "velocity for an unknown atom id");
      out[it->second].vx = v[1];
      out[it->second].vy = v[2];
      out[it->second].wz = v[6];
    }
  }
  return out;
}

std::vector<RawGrain> read_table(LineReader& r) {
  std::vector<RawGrain> out;
  std::string s;
  while (r.next(s)) {
    std::istringstream ss(s.substr(0, s.find('#')));
    RawGrain g{0, 0, 0, 0};
    if (!(ss >> g.id)) continue;
    if (!(ss >> g.x >> g.y >> g.radius)) bad_file(r.path, r.line, "expected: id x y radius");
    out.push_back(g);
  }
  return out;
}

ImportFormat detect(const std::string& path) {
  std::ifstream in(path);
  std::string s;
  for (int k = 0; k < 50 && std::getline(in, s); ++k) {
    if (s.rfind("ITEM:", 0) == 0) return ImportFormat::LammpsDump;
    if (s.find(" atoms") != std::string::npos || s.rfind("Atoms", 0) == 0) return ImportFormat::LammpsData;
  }
  return ImportFormat::Table;
}

// Slab thickness of an imported bed: as given, else the mean diameter of its grains.
double import_thickness(const std::vector<RawGrain>& raw, const ImportOptions& opt) {
  if (opt.mass_model != MassModel::Slab) return 1.0;
  if (opt.thickness_m > 0.0) return opt.thickness_m;
  double sum = 0.0;
  for (const RawGrain& g : raw) sum += 2.0 * g.radius;
  return sum / static_cast<double>(raw.size());
}

// A dump that carries masses must agree with the chosen convention (1e-6 relative); otherwise
// say which convention its masses follow.
void check_dump_masses(const std::string& path, const std::vector<RawGrain>& raw, const Bed& bed) {
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const RawGrain& g = raw[i];
    if (g.mass < 0.0) continue;
    const double ours = bed.grains.mass_kg[i];
    if (std::fabs(g.mass - ours) <= 1e-6 * std::max(std::fabs(g.mass), ours)) continue;
    const double areal = g.mass / (kPi * g.radius * g.radius);
    const double sphere = g.mass / (4.0 / 3.0 * kPi * g.radius * g.radius * g.radius);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "grain %lld: the file's mass %.9g kg differs from the %s convention's %.9g kg; the file's masses "
                  "match density/disc with an areal density of %.6g kg/m^2 (mass_model slab with density_kgpm3 x "
                  "thickness_m = %.6g, or disc with density_kgpm3 %.6g) or density/sphere with %.6g kg/m^3",
                  g.id, g.mass, to_string(bed.mass_model).c_str(), ours, areal, areal, areal, sphere);
    bad_file(path, 0, buf);
  }
}

}  // namespace

Bed import_bed(const std::string& path, const ImportOptions& opt) {
  LineReader r{std::ifstream(path), path};
  if (!r.in) bad_file(path, 0, "cannot open bed file for import");
  const ImportFormat f = opt.format == ImportFormat::Auto ? detect(path) : opt.format;
  std::vector<RawGrain> raw = f == ImportFormat::LammpsDump   ? read_dump(r)
                              : f == ImportFormat::LammpsData ? read_data(r)
                                                              : read_table(r);
  if (raw.empty()) bad_file(path, 0, "no grains found");
  std::sort(raw.begin(), raw.end(), [](const RawGrain& a, const RawGrain& b) { return a.id < b.id; });
  Bed bed;
  bed.mass_model = opt.mass_model;
  bed.thickness_m = import_thickness(raw, opt);
  bed.density_kgpm3 = opt.density_kgpm3;
  bed.inertia_factor = opt.inertia_factor;
  bed.gravity_mps2 = opt.gravity_mps2;
  double xmin = 1e300, xmax = -1e300, zmax = -1e300;
  for (const RawGrain& g : raw) {
    if (!(g.radius > 0.0)) bad_file(path, 0, "grain " + std::to_string(g.id) + " has radius <= 0");
    const std::size_t i = bed.grains.add(g.x, -g.y, g.radius,
                                         grain_mass(opt.mass_model, opt.density_kgpm3, g.radius, bed.thickness_m),
                                         opt.inertia_factor);
    bed.grains.vx_mps[i] = g.vx;
    bed.grains.vz_mps[i] = -g.vy;
    bed.grains.omega_radps[i] = -g.wz;
    xmin = std::min(xmin, g.x - g.radius);
    xmax = std::max(xmax, g.x + g.radius);
    zmax = std::max(zmax, -g.y + g.radius);
  }
  // Corrupt coordinates (found by fuzzing: x = 9.7e13 m) would make the surface bins and cell
  // grids unbounded: a bed spans at most 1e5 of its largest grain diameters.
  double zmin = 1e300, rmax = 0.0;
  for (const RawGrain& g : raw) zmin = std::min(zmin, -g.y - g.radius), rmax = std::max(rmax, g.radius);
  if (!(std::max(xmax - xmin, zmax - zmin) <= 1e5 * 2.0 * rmax)) {
    bad_file(path, 0, "grains span more than 1e5 grain diameters (corrupt coordinates or radii?)");
  }
  check_dump_masses(path, raw, bed);
  bed.walls.left_x_m = xmin;
  bed.walls.right_x_m = xmax;
  bed.walls.floor_z_m = zmax;
  bed.info["imported_from"] = path;
  bed.info["original_ids"] = "sorted by original id, renumbered 0..N-1";
  normalise_surface(bed);
  sort_spatially(bed);
  return bed;
}

}  // namespace drft::dem
