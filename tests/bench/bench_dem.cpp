// DEM throughput on the paper-size bed (~15,000 grains, 40 D x 8 D, D/d = 6.7,
// E = 1e7 Pa, sphere masses as in LAMMPS 2D, dt = 1e-5 s), with LAMMPS on the
// same bed in the same run when `lmp` is installed.
//
//   DRFT_DEM_BENCH_BED=path/to/bed.bed build/bench/bench_dem
//
// Without the variable the bed is built once from data/configs/dem_bed_paper.json
// (about a minute) and cached as ./dem_bench_bed.bed. Counters (one core):
//   drft:   particle_steps_per_s = grains x steps / CPU time of the loop,
//           wall_particle_steps_per_s = the same per wall-clock second;
//   LAMMPS: particle_steps_per_s = per wall second of its "Loop time",
//           cpu_particle_steps_per_s = per CPU second (Loop time x its "% CPU use").
// On a shared machine compare CPU rates; wall rates depend on the load.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/dem/dem_output.hpp"
#include "drft/dem/impact.hpp"

namespace {

using namespace drft::dem;
namespace fs = std::filesystem;

constexpr double kDt = 1e-5;
constexpr double kProjectileRadius = 0.016150 / 2;  // D = 16.15 mm
constexpr int kImpactSteps = 2000;                   // 20 ms of an Fr 24, 45 deg impact

struct BenchSetup {
  Bed bed;
  ContactParams contact;
};

const BenchSetup& setup() {
  static const BenchSetup s = [] {
    const std::string cfg_path = std::string(DRFT_SOURCE_DIR) + "/data/configs/dem_bed_paper.json";
    const BedJob job = read_bed_job(drft::load_json_file(cfg_path), "");
    BenchSetup out;
    out.contact = job.contact;
    const char* env = std::getenv("DRFT_DEM_BENCH_BED");
    const std::string path = env != nullptr ? env : "dem_bench_bed.bed";
    if (fs::exists(path)) {
      out.bed = load_bed(path);
    } else {
      std::fprintf(stderr, "building the benchmark bed (%d grains)...\n", job.deposit.grain_count);
      out.bed = build_bed(job.deposit, make_contact_law(job.contact));
      save_bed(out.bed, path);
    }
    return out;
  }();
  return s;
}

DiscBody projectile(const Bed& bed, double froude, double angle_deg) {
  DiscBody d;
  d.radius_m = kProjectileRadius;
  d.mass_kg = grain_mass(bed.mass_model, bed.density_kgpm3, d.radius_m, bed.thickness_m);
  d.inertia_kgm2 = 0.4 * d.mass_kg * d.radius_m * d.radius_m;
  const double v = drft::speed_from_froude(froude, bed.gravity_mps2, d.radius_m);
  d.x_m = bed.walls.left_x_m + 0.2 * bed.walls.width_m();
  d.z_m = -d.radius_m;
  d.vx_mps = v * std::cos(drft::deg_to_rad(angle_deg));
  d.vz_mps = v * std::sin(drft::deg_to_rad(angle_deg));
  return d;
}

void report(benchmark::State& state, double grains, double steps) {
  state.counters["grains"] = grains;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(grains * steps, benchmark::Counter::kIsRate);
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void BM_DemSettledBed(benchmark::State& state) {
  const BenchSetup& s = setup();
  Simulation sim = make_simulation(s.bed, make_contact_law(s.contact), kDt);
  const int steps = 500;
  const auto t0 = Clock::now();
  for (auto _ : state) sim.run_steps(steps);
  const double wall = seconds_since(t0);
  const double work = static_cast<double>(s.bed.grains.size()) * steps * static_cast<double>(state.iterations());
  report(state, static_cast<double>(s.bed.grains.size()), static_cast<double>(steps) * state.iterations());
  state.counters["wall_particle_steps_per_s"] = work / wall;
  state.counters["neighbor_builds"] = static_cast<double>(sim.neighbor_builds());
}

// Impact at Fr 24, 45 deg; trajectory sampled every 10 steps; a full frame
// (LAMMPS dump + VTK) every `frame_every` steps (0: none).
void BM_DemImpact(benchmark::State& state) {
  const BenchSetup& s = setup();
  const ContactLaw law = make_contact_law(s.contact);
  const int frame_every = static_cast<int>(state.range(0));
  const fs::path dir = fs::temp_directory_path() / "drft_bench_dem_frames";
  double wall = 0.0, builds = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Simulation sim = make_simulation(s.bed, law, kDt);
    const int k = sim.add_disc(projectile(s.bed, 24.0, 45.0));
    FrameWriter fw{dir.string(), true, true, 0};
    std::vector<TrajectorySample> traj;
    const std::size_t builds0 = sim.neighbor_builds();
    state.ResumeTiming();
    const auto t0 = Clock::now();
    for (int step = 1; step <= kImpactSteps; ++step) {
      sim.step();
      if (step % 10 == 0) {
        const DiscBody& b = sim.disc(k);
        traj.push_back({sim.time_s(), b.x_m, b.z_m, b.phi_rad, b.vx_mps, b.vz_mps, b.omega_radps, b.grain_contacts});
      }
      if (frame_every > 0 && step % frame_every == 0) fw.write(sim);
    }
    wall += seconds_since(t0);
    builds += static_cast<double>(sim.neighbor_builds() - builds0);
    benchmark::DoNotOptimize(traj.data());
  }
  fs::remove_all(dir);
  const double n = static_cast<double>(s.bed.grains.size());
  report(state, n, static_cast<double>(kImpactSteps) * state.iterations());
  state.counters["wall_particle_steps_per_s"] = n * kImpactSteps * static_cast<double>(state.iterations()) / wall;
  state.counters["neighbor_builds"] = builds / static_cast<double>(state.iterations());
}

// --- LAMMPS on the same bed ---------------------------------------------------

std::string write_lammps_case(const Bed& bed, const ContactParams& c, const DiscBody* disc, int steps,
                              int dump_every, const fs::path& dir) {
  fs::create_directories(dir);
  const Particles& p = bed.grains;
  const std::size_t n = p.size() + (disc != nullptr ? 1 : 0);
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, -p.z_m[i] + p.radius_m[i]);
  {
    std::ofstream f(dir / "bed.data");
    f.precision(17);
    f << "drft bed for LAMMPS\n\n" << n << " atoms\n" << (disc != nullptr ? 2 : 1) << " atom types\n"
      << bed.walls.left_x_m << " " << bed.walls.right_x_m << " xlo xhi\n"
      << -bed.walls.floor_z_m << " " << top + 0.2 << " ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
      f << i + 1 << " 1 " << 2 * p.radius_m[i] << " " << bed.density_kgpm3 << " " << p.x_m[i] << " " << -p.z_m[i]
        << " 0\n";
    }
    if (disc != nullptr) {
      f << n << " 2 " << 2 * disc->radius_m << " " << bed.density_kgpm3 << " " << disc->x_m << " " << -disc->z_m
        << " 0\n";
    }
    f << "\nVelocities\n\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
      f << i + 1 << " " << p.vx_mps[i] << " " << -p.vz_mps[i] << " 0 0 0 " << -p.omega_radps[i] << "\n";
    }
    if (disc != nullptr) f << n << " " << disc->vx_mps << " " << -disc->vz_mps << " 0 0 0 0\n";
  }
  char law[512];
  std::snprintf(law, sizeof law, "hertz/material %.9g %.9g %.9g tangential mindlin NULL %.9g %.9g damping tsuji",
                c.youngs_modulus_pa, c.restitution, c.poisson_ratio, c.tangential_damping_ratio, c.friction);
  std::ofstream in(dir / "in.bench");
  in << "units si\ndimension 2\natom_style sphere\natom_modify map array\nboundary f f p\n"
     << "comm_modify vel yes\nnewton off\n"
     << "read_data bed.data\n"
     << "pair_style granular\npair_coeff * * " << law << "\n"
     << "fix floor all wall/gran granular " << law << " yplane " << -bed.walls.floor_z_m << " NULL\n"
     << "fix sides all wall/gran granular " << law << " xplane " << bed.walls.left_x_m << " "
     << bed.walls.right_x_m << "\n"
     << "fix nve all nve/sphere\nfix 2d all enforce2d\nfix grav all gravity " << bed.gravity_mps2
     << " vector 0 -1 0\n"
     << "neighbor " << 0.3 * p.mean_radius() << (disc != nullptr ? " multi\ncomm_modify mode multi" : " bin") << "\n"
     << "neigh_modify delay 0 every 1 check yes\ntimestep " << kDt << "\nthermo 1000\n";
  if (disc != nullptr) {
    in << "group proj id " << n << "\nvariable px equal x[" << n << "]\nvariable py equal y[" << n << "]\n"
       << "fix traj all print 10 \"${px} ${py}\" file traj.txt screen no\n";
  }
  if (dump_every > 0) in << "dump d all custom " << dump_every << " dump.*.txt id type x y radius vx vy omegaz\n";
  in << "run " << steps << "\n";
  return (dir / "in.bench").string();
}

struct LammpsTime {
  double loop_s = -1.0;    // "Loop time of ..." [s], < 0 when LAMMPS is unavailable
  double cpu_fraction = 1.0;  // "... % CPU use" / 100
};

// Runs lmp in `dir`.
LammpsTime run_lammps(const fs::path& dir) {
  const std::string cmd = "cd " + dir.string() + " && lmp -in in.bench -log log.lammps > out.txt 2>&1";
  LammpsTime out;
  if (std::system(cmd.c_str()) != 0) return out;
  std::ifstream log(dir / "log.lammps");
  std::stringstream ss;
  ss << log.rdbuf();
  std::smatch m;
  const std::string text = ss.str();
  if (!std::regex_search(text, m, std::regex("Loop time of ([0-9.eE+-]+) on 1 procs"))) return out;
  out.loop_s = std::stod(m[1]);
  if (std::regex_search(text, m, std::regex("([0-9.]+)% CPU use"))) out.cpu_fraction = std::stod(m[1]) / 100.0;
  return out;
}

void lammps_case(benchmark::State& state, bool impact) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) {
    state.SkipWithError("lmp not installed (apt-get install lammps)");
    return;
  }
  const BenchSetup& s = setup();
  const DiscBody d = projectile(s.bed, 24.0, 45.0);
  const fs::path dir = fs::temp_directory_path() / (impact ? "drft_bench_lammps_impact" : "drft_bench_lammps_bed");
  const int steps = impact ? kImpactSteps : 500;
  write_lammps_case(s.bed, s.contact, impact ? &d : nullptr, steps, impact ? static_cast<int>(state.range(0)) : 0, dir);
  double cpu = 0.0;
  for (auto _ : state) {
    const LammpsTime t = run_lammps(dir);
    if (t.loop_s <= 0.0) {
      state.SkipWithError("LAMMPS run failed; see out.txt in the case directory");
      return;
    }
    state.SetIterationTime(t.loop_s);
    cpu += t.loop_s * t.cpu_fraction;
  }
  fs::remove_all(dir);
  const double n = static_cast<double>(s.bed.grains.size() + (impact ? 1 : 0));
  report(state, n, static_cast<double>(steps) * state.iterations());
  state.counters["cpu_particle_steps_per_s"] = n * steps * static_cast<double>(state.iterations()) / cpu;
}

void BM_LammpsSettledBed(benchmark::State& state) { lammps_case(state, false); }
void BM_LammpsImpact(benchmark::State& state) { lammps_case(state, true); }

BENCHMARK(BM_DemSettledBed)->Unit(benchmark::kMillisecond)->Iterations(4);
BENCHMARK(BM_DemImpact)->Arg(0)->Arg(500)->Arg(50)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_LammpsSettledBed)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_LammpsImpact)->Arg(500)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
