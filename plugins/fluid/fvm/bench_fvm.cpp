// Cost of one fvm fluid step on the seed's slot (10 x 1 x 30 cells, 120 x 33
// x 130 mm, Table 2), with a porosity field that changes every step as a
// fluidised bed's does. Prints microseconds per step; not a test.
// Usage: bench_fluid_fvm [laminar|k-epsilon] [coupling interval] [steps] [key=value ...]
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "../common/fluid_test_support.hpp"
#include "fvm_solver.hpp"

int main(int argc, char** argv) {
  using namespace ovoid;
  using namespace ovoid::fluid::test;
  const std::string model = argc > 1 ? argv[1] : "k-epsilon";
  const int interval = argc > 2 ? std::atoi(argv[2]) : 50;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 2000;
  const double dt = 3.696e-5 * interval, U = 1.2;  // seed DEM time step times the interval
  std::map<std::string, std::string> values{
      {"cells", "10,1,30"}, {"superficial_velocity", "1.2"}, {"viscosity_model", model}};
  for (int a = 4; a < argc; ++a) {  // further [fluid] settings, key=value
    const std::string kv = argv[a];
    const auto eq = kv.find('=');
    if (eq != std::string::npos) values[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  auto s = make_solver<fluid::FvmSolver>(values);
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.12, 0.033, 0.13});
  auto set_bed = [&](double t) {  // a bubbling-like porosity wave over a bed of 0.4-0.6
    for (int k = 0; k < 30; ++k)
      for (int i = 0; i < 10; ++i) {
        const double eps = k < 20 ? 0.5 + 0.1 * std::sin(6.0 * t + 0.7 * i + 0.3 * k) : 1.0;
        const std::size_t P = c.index(i, 0, k);
        c.porosity[P] = eps;
        c.drag_beta[P] = eps < 1 ? ergun_beta(U, eps, 3.7e-3, 0.764) : 0.0;
      }
  };
  set_bed(0);
  s->initialise(fluid_context(), c);
  double iterations = 0;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (int n = 0; n < steps; ++n) {
    set_bed((n + 1) * dt);
    s->advance(fluid_context(n * dt), c, dt);
    Figures f;
    s->monitors(c, f);
    iterations += f.find("solver_iterations")->value;
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  const double cpu_us = 1e6 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  Figures f;
  s->monitors(c, f);
  std::printf("%s, fluid dt %.3g s: %.1f us CPU (%.1f us wall) per fluid step, %.2f outer iterations per step, "
              "pressure drop %.1f Pa, mass balance error %.2e\n",
              model.c_str(), dt, cpu_us / steps, us / steps, iterations / steps, f.find("pressure_drop")->value,
              f.find("mass_balance_error")->value);
}
