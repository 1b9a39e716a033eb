// Test helpers shared by the fluid-solver tests: build a solver from run-file
// style values (checked like the run-file validator does), make a hand-made
// CellStore, and the Ergun (1952) fixed-bed pressure gradient as an
// independent reference.
#pragma once
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "ovoid/cells.hpp"
#include "ovoid/fluid.hpp"
#include "ovoid/params.hpp"

namespace ovoid::fluid::test {

// Gas of the seed's Table 2.
constexpr double rho_air = 1.2;     // kg/m^3
constexpr double mu_air = 1.8e-5;   // Pa s
constexpr double g = 9.81;          // m/s^2

inline PluginContext plugin_context(double rho = rho_air, double mu = mu_air) {
  PluginContext c;
  c.gas_density = rho;
  c.gas_viscosity = mu;
  c.gravity = {0, 0, -g};
  return c;
}
inline FluidContext fluid_context(double time = 0, double rho = rho_air, double mu = mu_air,
                                  double gz = -g) {
  FluidContext c;
  c.gas_density = rho;
  c.gas_viscosity = mu;
  c.gravity = {0, 0, gz};
  c.time = time;
  return c;
}

// Validates each given value against the solver's declaration (as the run
// file does), then constructs the solver.
template <class Solver>
std::unique_ptr<Solver> make_solver(const std::map<std::string, std::string>& values,
                                    const PluginContext& ctx = plugin_context()) {
  ParamSpecs specs;
  Solver::declare(specs);
  for (const auto& [key, value] : values) {
    const ParamSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == key) spec = &s;
    if (!spec) throw std::invalid_argument("unknown parameter " + key);
    const std::string why = check_value(*spec, value);
    if (!why.empty()) throw std::invalid_argument(key + ": expected " + why);
  }
  return std::make_unique<Solver>(ParamSet("fluid", specs, values), ctx);
}

// Cells of the solver's grid request over the box [lo, hi].
inline CellStore make_cells(const GridRequest& g, Vec3 lo, Vec3 hi) {
  return CellStore(g.nx, g.ny, g.nz, lo, hi);
}

// Ergun (1952) fixed-bed pressure gradient -dp/dz (Pa/m) for superficial
// velocity U, porosity eps, particles of d_v and sphericity phi:
//   150 mu (1-eps)^2 U / (eps^3 (phi d_v)^2) + 1.75 rho (1-eps) U^2 / (eps^3 phi d_v).
inline double ergun_gradient(double U, double eps, double d_v, double phi,
                             double mu = mu_air, double rho = rho_air) {
  const double d = phi * d_v;
  return 150 * mu * (1 - eps) * (1 - eps) * U / (eps * eps * eps * d * d) +
         1.75 * rho * (1 - eps) * U * U / (eps * eps * eps * d);
}
// The cell drag field beta (kg m^-3 s^-1) that reproduces Ergun in ovoid's
// gas momentum balance: with u = U/eps, eps dp/dz = -beta u, so
// beta = eps^2 (-dp/dz) / U.
inline double ergun_beta(double U, double eps, double d_v, double phi) {
  return eps * eps * ergun_gradient(U, eps, d_v, phi) / U;
}

}  // namespace ovoid::fluid::test
