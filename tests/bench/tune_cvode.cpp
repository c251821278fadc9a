// CVODE and quadrature settings over the default 55 x 65 grid (or 11 x 13 with "coarse"), against a
// reference with 100x tighter tolerances (docs/benchmarks.md, "CVODE settings"):
//   build/bench/tune_cvode [coarse] SETTINGS...
// "noref" skips the reference (for instruction profiles). Each SETTINGS is a comma-separated list of key=value (or "default"):
//   max_order, lsetup, jac_freq, dgmax, newton_iters, conv_coef, stab (0/1), eta_fixed_max, eta_max,
//   lean (0/1), small_ls (0/1), vatol (velocity atol factor), jacobian (analytic/dq), adaptive_order (0/1), order, transition_order, max_step, initial_step.
// Prints per setting: median and max steps, RHS, Newton iterations, setups and Jacobians per impact,
// CPU time, the largest max-depth error against the reference and the outcome differences.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "paper_example_spec.hpp"
#include "thread_cpu.hpp"

namespace {
using namespace drft;

using bench::thread_cpu_seconds;

ImpactSpec base_spec() { return bench::paper_example_spec(); }

void apply(ImpactSpec& s, const std::string& key, const std::string& v) {
  CvodeTuning& t = s.solver.cvode;
  const double x = v == "analytic" || v == "dq" ? 0.0 : std::stod(v);
  if (key == "max_order") t.max_order = static_cast<int>(x);
  else if (key == "lsetup") t.lsetup_frequency = static_cast<long>(x);
  else if (key == "jac_freq") t.jac_eval_frequency = static_cast<long>(x);
  else if (key == "dgmax") t.dgmax_lsetup = x;
  else if (key == "newton_iters") t.max_nonlin_iters = static_cast<int>(x);
  else if (key == "conv_coef") t.nonlin_conv_coef = x;
  else if (key == "stab") t.stability_limit_detection = x != 0;
  else if (key == "eta_fixed_max") t.eta_fixed_max = x;
  else if (key == "eta_max") t.eta_max = x;
  else if (key == "lean") t.lean_vector_ops = x != 0;
  else if (key == "small_ls") t.small_dense_solver = x != 0;
  else if (key == "jacobian") s.solver.analytic_jacobian = v == "analytic";
  else if (key == "adaptive_order") s.solver.integration.adaptive_order = x != 0;
  else if (key == "order") s.solver.integration.order = static_cast<int>(x);
  else if (key == "transition_order") s.solver.integration.transition_order = static_cast<int>(x);
  else if (key == "max_step") s.solver.max_step_scaled = x;
  else if (key == "initial_step") s.solver.initial_step_scaled = x;
  else if (key == "rtol") s.solver.rtol = x;
  else if (key == "atol") s.solver.atol_scaled = x;
  else if (key == "vatol") s.solver.velocity_atol_factor = x;
  else std::fprintf(stderr, "unknown key %s\n", key.c_str());
}

ImpactSpec parse(const std::string& settings) {
  ImpactSpec s = base_spec();
  std::stringstream in(settings);
  std::string kv;
  while (std::getline(in, kv, ',')) {
    const auto eq = kv.find('=');
    if (eq != std::string::npos) apply(s, kv.substr(0, eq), kv.substr(eq + 1));
  }
  return s;
}

struct Cell {
  double fr, angle;
};

std::vector<Cell> grid(bool coarse) {
  const int na = coarse ? 11 : 55, nf = coarse ? 13 : 65;
  std::vector<Cell> g;
  for (int a = 0; a < na; ++a) {
    for (int f = 0; f < nf; ++f) g.push_back({3.553 + f * (24.87 - 3.553) / (nf - 1), 20 + 50.0 * a / (na - 1)});
  }
  return g;
}

LaunchSpec launch(const ImpactSpec& s, const Cell& c) {
  LaunchSpec l = s.launch;
  l.froude = c.fr;
  l.angle_rad = deg_to_rad(c.angle);
  return l;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double maximum(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

}  // namespace

int main(int argc, char** argv) {
  bool coarse = false, reference = true;
  std::vector<std::string> settings;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "coarse") coarse = true;
    else if (a == "noref") reference = false;  // counts only (profiling): no reference solves
    else settings.push_back(a);
  }
  if (settings.empty()) settings.push_back("default");
  const std::vector<Cell> cells = grid(coarse);
  ImpactSpec ref_spec = base_spec();
  ref_spec.solver.rtol *= 0.01;
  ref_spec.solver.atol_scaled *= 0.01;
  ref_spec.solver.velocity_atol_factor = 1.0;  // every component at the tight atol (the reference of every round)
  ImpactSolver ref(ref_spec);
  std::vector<ImpactResult> truth;
  for (const Cell& c : cells) truth.push_back(reference ? ref.solve(launch(ref_spec, c)) : ImpactResult{});
  for (const std::string& set : settings) {
    const ImpactSpec spec = parse(set);
    ImpactSolver solver(spec);
    std::vector<double> steps, rhs, iters, setups, jacs, cpu;
    double err = 0, travel_err = 0;
    std::vector<double> errs;
    std::size_t worst = 0;
    int diffs = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const double t0 = thread_cpu_seconds();
      const ImpactResult r = solver.solve(launch(spec, cells[i]));
      cpu.push_back(thread_cpu_seconds() - t0);
      steps.push_back(static_cast<double>(r.stats.steps));
      rhs.push_back(static_cast<double>(r.stats.rhs_evals));
      iters.push_back(static_cast<double>(r.stats.nonlin_iters));
      setups.push_back(static_cast<double>(r.stats.lin_setups));
      jacs.push_back(static_cast<double>(r.stats.jac_evals));
      const double e = std::fabs(r.max_depth_over_radius - truth[i].max_depth_over_radius);
      errs.push_back(e);
      if (e > err) worst = i;
      err = std::max(err, e);
      diffs += r.outcome != truth[i].outcome;
      travel_err = std::max(travel_err, std::fabs((r.final_state.x - r.x_at_max_depth) -
                                                  (truth[i].final_state.x - truth[i].x_at_max_depth)));
    }
    double total = 0;
    for (double c : cpu) total += c;
    std::printf("%-40s steps %4.0f (max %5.0f) rhs %4.0f (max %5.0f) newton %4.0f setups %3.0f jac %3.0f | "
                "cpu median %.3f ms max %.3f ms total %.3f s | depth err %.2e R, travel err %.2e R, outcome diffs %d / %zu\n",
                set.c_str(), median(steps), maximum(steps), median(rhs), maximum(rhs), median(iters), median(setups),
                median(jacs), median(cpu) * 1e3, maximum(cpu) * 1e3, total, err, travel_err, diffs, cells.size());
    if (reference) {
      std::sort(errs.begin(), errs.end());
      std::printf("  depth error: median %.2e, 99th percentile %.2e R; largest at Fr %.3f, %.2f deg\n", errs[errs.size() / 2],
                  errs[errs.size() * 99 / 100], cells[worst].fr, cells[worst].angle);
    }
  }
  return 0;
}
