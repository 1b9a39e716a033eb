// Cost of fvm fluid steps with a porosity field that changes every step as a
// fluidised bed's does. Prints figures; not a test.
//
//   bench_fluid_fvm [laminar|k-epsilon] [coupling interval] [steps] [key=value ...]
//     the seed's slot (10 x 1 x 30 cells, 120 x 33 x 130 mm, Table 2): us per step
//   bench_fluid_fvm grids [steps] [repeats] [grid=NXxNYxNZ] [key=value ...]
//     laminar 3-D beds of 20x20x50, 40x40x60 and 32x32x100 cells (5 mm cells),
//     coupling interval 50, with each pressure solver: us per cell per fluid
//     step, the median of `repeats` runs, run in turn (grid by grid, solver by
//     solver, then again), and where the time goes. grid= runs that grid alone;
//     key=value go to the KSP solvers' [fluid] settings. One core: OMP_NUM_THREADS=1.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "../common/fluid_test_support.hpp"
#include "fvm_solver.hpp"

namespace {
using namespace ovoid;
using namespace ovoid::fluid::test;
using Values = std::map<std::string, std::string>;

constexpr double kDemStep = 3.696e-5, kU = 1.2;  // seed DEM time step (s), inlet (m/s)

// A bubbling-like porosity wave (0.4-0.6) over the lower two thirds, gas above.
void set_bed(CellStore& c, double t) {
  const int bed_top = 2 * c.nz / 3;
  for (int k = 0; k < c.nz; ++k)
    for (int j = 0; j < c.ny; ++j)
      for (int i = 0; i < c.nx; ++i) {
        const double eps = k < bed_top ? 0.5 + 0.1 * std::sin(6.0 * t + 0.7 * i + 0.5 * j + 0.3 * k) : 1.0;
        const std::size_t P = c.index(i, j, k);
        c.porosity[P] = eps;
        c.drag_beta[P] = eps < 1 ? ergun_beta(kU, eps, 3.7e-3, 0.764) : 0.0;
      }
}

double monitor(const FluidSolver& s, const CellStore& c, const char* name) {
  Figures f;
  s.monitors(c, f);
  return f.find(name)->value;
}

int slot(int argc, char** argv) {
  const std::string model = argc > 1 ? argv[1] : "k-epsilon";
  const int interval = argc > 2 ? std::atoi(argv[2]) : 50;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 2000;
  const double dt = kDemStep * interval;
  Values values{{"cells", "10,1,30"}, {"superficial_velocity", "1.2"}, {"viscosity_model", model}};
  for (int a = 4; a < argc; ++a) {  // further [fluid] settings, key=value
    const std::string kv = argv[a];
    const auto eq = kv.find('=');
    if (eq != std::string::npos) values[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  auto s = make_solver<fluid::FvmSolver>(values);
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.12, 0.033, 0.13});
  set_bed(c, 0);
  s->initialise(fluid_context(), c);
  double iterations = 0;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (int n = 0; n < steps; ++n) {
    set_bed(c, (n + 1) * dt);
    s->advance(fluid_context(n * dt), c, dt);
    iterations += monitor(*s, c, "solver_iterations");
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  const double cpu_us = 1e6 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  std::printf("%s, fluid dt %.3g s: %.1f us CPU (%.1f us wall) per fluid step, %.2f outer iterations per step, "
              "pressure drop %.1f Pa, mass balance error %.2e\n",
              model.c_str(), dt, cpu_us / steps, us / steps, iterations / steps,
              monitor(*s, c, "pressure_drop"), monitor(*s, c, "mass_balance_error"));
  return 0;
}

struct Solver {
  const char* label;
  Values values;
};

struct Run {  // one run's figures, per cell and fluid step
  double us = 0, momentum = 0, matrix = 0, solve = 0;  // us
  double outer = 0, linear = 0;  // outer iterations per step, pressure iterations per outer iteration
  double drop = 0;               // pressure drop at the end, Pa
};

Run run(const std::array<int, 3>& n, const Solver& solver, int steps) {
  Values values{{"cells", std::to_string(n[0]) + "," + std::to_string(n[1]) + "," + std::to_string(n[2])},
                {"superficial_velocity", "1.2"}, {"viscosity_model", "laminar"}};
  for (const auto& [k, v] : solver.values) values[k] = v;
  auto s = make_solver<fluid::FvmSolver>(values);
  const double h = 0.005, dt = 50 * kDemStep;  // cell size (m), fluid step (s)
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {h * n[0], h * n[1], h * n[2]});
  set_bed(c, 0);
  s->initialise(fluid_context(), c);
  set_bed(c, dt);
  s->advance(fluid_context(0), c, dt);  // first step: set-up, plug flow to the bed's flow
  const fluid::FvmSolver::Cost before = s->cost();
  double outer = 0, linear = 0;
  for (int step = 1; step <= steps; ++step) {
    set_bed(c, (step + 1) * dt);
    s->advance(fluid_context(step * dt), c, dt);
    outer += monitor(*s, c, "solver_iterations");
    linear += monitor(*s, c, "pressure_solver_iterations");
  }
  const fluid::FvmSolver::Cost& after = s->cost();
  const double per = 1e6 / (static_cast<double>(c.size()) * steps);
  Run r;
  r.us = (after.step - before.step) * per;
  r.momentum = (after.momentum - before.momentum) * per;
  r.matrix = (after.pressure_matrix - before.pressure_matrix) * per;
  r.solve = (after.pressure_solve - before.pressure_solve) * per;
  r.outer = outer / steps;
  r.linear = outer > 0 ? linear / outer : 0;
  r.drop = monitor(*s, c, "pressure_drop");
  return r;
}

Run median(std::vector<Run> runs) {
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.us < b.us; });
  return runs[runs.size() / 2];
}

int grids(int argc, char** argv) {
  const int steps = argc > 2 ? std::atoi(argv[2]) : 4;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  std::vector<std::array<int, 3>> sizes{{20, 20, 50}, {40, 40, 60}, {32, 32, 100}};
  Values ksp_values{{"pressure_solver", "ksp"}};
  for (int a = 4; a < argc; ++a) {
    const std::string kv = argv[a];
    const auto eq = kv.find('=');
    if (eq == std::string::npos) continue;
    if (kv.substr(0, eq) != "grid") {
      ksp_values[kv.substr(0, eq)] = kv.substr(eq + 1);
      continue;
    }
    std::array<int, 3> n{};
    if (std::sscanf(kv.c_str() + eq + 1, "%dx%dx%d", &n[0], &n[1], &n[2]) == 3) sizes = {n};
  }
  std::vector<Solver> solvers{{"Eigen (auto)", {{"pressure_solver", "auto"}}}};
#ifdef OVOID_HAVE_PETSC
  for (const auto& [label, pc] : {std::pair<const char*, const char*>{"KSP CG+BoomerAMG", "hypre"},
                                  {"KSP CG+GAMG", "gamg"}}) {
    Solver ksp{label, ksp_values};
    if (!ksp.values.count("pressure_pc")) ksp.values["pressure_pc"] = pc;
    solvers.push_back(ksp);
  }
#endif
  std::vector<std::vector<std::vector<Run>>> runs(sizes.size(), std::vector<std::vector<Run>>(solvers.size()));
  for (int r = 0; r < repeats; ++r)
    for (std::size_t g = 0; g < sizes.size(); ++g)
      for (std::size_t v = 0; v < solvers.size(); ++v) runs[g][v].push_back(run(sizes[g], solvers[v], steps));
  std::printf("laminar, coupling interval 50 (fluid dt %.3g s), %d timed steps per run, median of %d runs;\n"
              "us per cell per fluid step (wall): total = momentum + pressure matrix + pressure solve + rest\n",
              50 * kDemStep, steps, repeats);
  std::printf("%-12s %-18s %8s %9s %8s %8s %7s %9s %9s\n", "cells", "pressure solver", "total", "momentum", "matrix",
              "solve", "outer", "p-iters", "drop Pa");
  for (std::size_t g = 0; g < sizes.size(); ++g)
    for (std::size_t v = 0; v < solvers.size(); ++v) {
      const Run m = median(runs[g][v]);
      const std::string cells = std::to_string(sizes[g][0]) + "x" + std::to_string(sizes[g][1]) + "x" +
                                std::to_string(sizes[g][2]);
      std::printf("%-12s %-18s %8.2f %9.2f %8.2f %8.2f %7.1f %9.1f %9.2f\n", cells.c_str(), solvers[v].label, m.us,
                  m.momentum, m.matrix, m.solve, m.outer, m.linear, m.drop);
    }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "grids") return grids(argc, argv);
  return slot(argc, argv);
}
