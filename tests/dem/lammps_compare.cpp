// Term-by-term check of the contact law against LAMMPS (outside CI; needs `lmp`).
//
//   build-dem/tests/dem_lammps_compare [workdir]
//
// Two-grain collisions (sphere masses and I = 0.4 m r^2 as LAMMPS 2D, the
// installed LAMMPS's tsuji = our tsuji_legacy): LAMMPS dumps the force and
// torque on grain 1 every step; the same collision runs here with the same dt;
// the program prints the largest per-step difference relative to the peak.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "drft/dem/contact_law.hpp"
#include "drft/dem/simulation.hpp"

namespace {

using namespace drft::dem;
namespace fs = std::filesystem;

struct Case {
  const char* name;
  double x1, y1, x2, y2;  // LAMMPS frame (y up) [m]
  double vx1, vy1, vx2, vy2, w1, w2;
  double r1, r2;
  const char* damping;  // LAMMPS keyword
  DampingModel ours;
  double mu;
};

struct Row { double fx, fy, tq; };

std::vector<Row> run_lammps(const Case& c, const fs::path& dir, double dt, int steps) {
  fs::create_directories(dir);
  std::ofstream d(dir / "two.data");
  d.precision(17);
  d << "two grains\n\n2 atoms\n1 atom types\n-0.02 0.02 xlo xhi\n-0.02 0.02 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
    << "Atoms # sphere\n\n1 1 " << 2 * c.r1 << " 2500 " << c.x1 << " " << c.y1 << " 0\n2 1 " << 2 * c.r2
    << " 2500 " << c.x2 << " " << c.y2 << " 0\n\nVelocities\n\n1 " << c.vx1 << " " << c.vy1 << " 0 0 0 " << c.w1
    << "\n2 " << c.vx2 << " " << c.vy2 << " 0 0 0 " << c.w2 << "\n";
  d.close();
  std::ofstream in(dir / "in.two");
  in << "units si\ndimension 2\natom_style sphere\natom_modify map array\nboundary f f p\ncomm_modify vel yes\n"
     << "newton off\nread_data two.data\npair_style granular\npair_coeff * * hertz/material 1e7 0.5 0.3 "
     << "tangential mindlin NULL 1.0 " << c.mu << " damping " << c.damping << "\n"
     << "fix 1 all nve/sphere\nfix 2 all enforce2d\nneighbor 0.001 bin\nneigh_modify delay 0 every 1 check yes\n"
     << "timestep " << dt << "\ndump d all custom 1 dump.txt id fx fy tqz\ndump_modify d sort id format float %.17g\n"
     << "thermo 100000\nrun " << steps << "\n";
  in.close();
  const std::string cmd = "cd " + dir.string() + " && lmp -in in.two -log none > out.txt 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "lmp failed, see %s/out.txt\n", dir.c_str());
    std::exit(1);
  }
  std::ifstream f(dir / "dump.txt");
  std::vector<Row> rows;
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("ITEM: ATOMS", 0) != 0) continue;
    std::getline(f, line);
    std::istringstream ss(line);
    int id;
    Row r{};
    ss >> id >> r.fx >> r.fy >> r.tq;
    rows.push_back(r);
    std::getline(f, line);
  }
  return rows;
}

std::vector<Row> run_ours(const Case& c, double dt, int steps) {
  ContactParams p;
  p.youngs_modulus_pa = 1e7;
  p.restitution = 0.5;
  p.poisson_ratio = 0.3;
  p.damping = c.ours;
  p.viscoelastic_damping = 0.5;  // LAMMPS: the middle hertz/material coefficient
  p.friction = c.mu;
  Particles g = make_particles({c.x1, c.x2}, {-c.y1, -c.y2}, {c.r1, c.r2}, MassModel::Sphere, 2500.0, 0.4);
  g.vx_mps = {c.vx1, c.vx2};
  g.vz_mps = {-c.vy1, -c.vy2};
  g.omega_radps = {-c.w1, -c.w2};
  BoxWalls w;
  w.has_floor = w.has_sides = false;
  SimulationOptions o;
  o.gravity_mps2 = 0.0;
  o.dt_s = dt;
  o.skin_m = 1e-3;
  Simulation s(std::move(g), make_contact_law(p), w, o);
  std::vector<Row> rows{{s.grains().fx_n[0], -s.grains().fz_n[0], -s.grains().torque_nm[0]}};
  for (int k = 0; k < steps; ++k) {
    s.step();
    rows.push_back({s.grains().fx_n[0], -s.grains().fz_n[0], -s.grains().torque_nm[0]});
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path work = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "drft_lammps_compare";
  const double r = 1.2e-3, dt = 2e-7;
  const int steps = 1500;
  const Case cases[] = {
      {"head-on, tsuji (LAMMPS 2021) vs tsuji_legacy", -1.001 * r, 0, 1.001 * r, 0, 0.5, 0, -0.5, 0, 0, 0, r, r,
       "tsuji", DampingModel::TsujiLegacy, 0.5},
      {"oblique sliding + spin, tsuji/mindlin", -1.001 * r, -0.4 * r, 1.001 * r, 0.4 * r, 0.5, 1.5, -0.5, -1.0, 300,
       -100, r, 0.8 * r, "tsuji", DampingModel::TsujiLegacy, 0.3},
      {"oblique sticking, tsuji/mindlin", -1.001 * r, -0.2 * r, 1.001 * r, 0.2 * r, 0.8, 0.05, -0.8, -0.05, 0, 0,
       r, r, "tsuji", DampingModel::TsujiLegacy, 0.5},
      {"oblique, viscoelastic/mindlin", -1.001 * r, -0.3 * r, 1.001 * r, 0.3 * r, 0.6, 0.4, -0.6, -0.4, 50, 0, r,
       0.9 * r, "viscoelastic", DampingModel::Viscoelastic, 0.4},
  };
  std::printf("| case | peak |F| [N] | max |dF|/peak (fx, fy) | max |d tau|/peak tau |\n|---|---|---|---|\n");
  int k = 0;
  for (const Case& c : cases) {
    const auto lmp = run_lammps(c, work / ("case" + std::to_string(k++)), dt, steps);
    const auto ours = run_ours(c, dt, steps);
    double peak = 0, peak_t = 0, dfx = 0, dfy = 0, dt_ = 0;
    const std::size_t n = std::min(lmp.size(), ours.size());
    for (std::size_t i = 0; i < n; ++i) {
      peak = std::max(peak, std::hypot(lmp[i].fx, lmp[i].fy));
      peak_t = std::max(peak_t, std::fabs(lmp[i].tq));
      dfx = std::max(dfx, std::fabs(lmp[i].fx - ours[i].fx));
      dfy = std::max(dfy, std::fabs(lmp[i].fy - ours[i].fy));
      dt_ = std::max(dt_, std::fabs(lmp[i].tq - ours[i].tq));
    }
    char tq[64] = "no torque";
    if (peak_t > 0) std::snprintf(tq, sizeof tq, "%.2e (peak %.3g N m)", dt_ / peak_t, peak_t);
    std::printf("| %s | %.4g | %.2e, %.2e | %s |\n", c.name, peak, dfx / peak, dfy / peak, tq);
  }
  return 0;
}
