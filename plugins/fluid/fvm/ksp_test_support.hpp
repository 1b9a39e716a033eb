// Pressure-correction problems for the KSP tests (test_fvm_ksp, and the
// solve on several ranks in tests/ranks): the face coefficients of a bed-like
// grid, the same operator applied face by face, and a solve by either solver.
#pragma once
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "../common/fluid_common.hpp"
#include "../common/fluid_test_support.hpp"
#include "mac_grid.hpp"
#include "pressure_correction.hpp"

namespace ovoid::fluid::ksp_test {

using test::ergun_beta;

// Face coefficients of an nx x ny x nz grid of 5 mm cells (walls, inlet at
// the bottom, outlet at the top) as a bed gives them: cell porosity random
// in 0.35-0.65 (a DEM bed's spread) below 2/3 of the height, gas (1) above;
// face porosity the mean of its two cells, Ergun drag, and the SIMPLEC
// d = eps A / (beta V) of a drag-dominated face, so d spans two decades.
struct Coefficients {
  MacGrid grid;
  std::array<FaceField, 3> faces;
};
inline Coefficients bed_coefficients(int nx, int ny, int nz, unsigned seed) {
  const double h = 0.005;
  Coefficients c{MacGrid(CellStore(nx, ny, nz, {0, 0, 0}, {nx * h, ny * h, nz * h})), {}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> porosity(0.35, 0.65);
  std::vector<double> eps(c.grid.cells());
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) eps[c.grid.cell(i, j, k)] = k < 2 * nz / 3 ? porosity(rng) : 1.0;
  for (int d = 0; d < 3; ++d) {
    FaceField& F = c.faces[d];
    F.connect(c.grid, d);
    for (std::size_t f = 0; f < F.eps.size(); ++f) {
      double sum = 0;
      int n = 0;
      for (std::ptrdiff_t P : {F.low_cell[f], F.up_cell[f]})
        if (P >= 0) sum += eps[static_cast<std::size_t>(P)], ++n;
      F.eps[f] = sum / n;
      const double beta = F.eps[f] < 0.99 ? ergun_beta(1.2, F.eps[f], 3.7e-3, 0.764) : 10.0;
      F.d[f] = F.eps[f] * c.grid.area[d] / (beta * c.grid.volume);
    }
  }
  return c;
}

// The same operator applied face by face (no matrix): flux eps A d (p'_low -
// p'_up) out of each cell, p' = 0 beyond the outlet, nothing through walls
// and the inlet. An independent check of the matrix both solvers assemble.
inline std::vector<double> apply_faces(const Coefficients& c, const std::vector<double>& p) {
  std::vector<double> out(p.size(), 0.0);
  for (int d = 0; d < 3; ++d) {
    const FaceField& F = c.faces[d];
    for (std::size_t f = 0; f < F.eps.size(); ++f) {
      if (F.fixed[f]) continue;
      const double a = F.eps[f] * c.grid.area[d] * F.d[f];
      const auto L = static_cast<std::size_t>(F.low_cell[f]);
      const double up = F.up_cell[f] < 0 ? 0.0 : p[static_cast<std::size_t>(F.up_cell[f])];
      out[L] += a * (p[L] - up);
      if (F.up_cell[f] >= 0) out[static_cast<std::size_t>(F.up_cell[f])] -= a * (p[L] - up);
    }
  }
  return out;
}

inline double norm(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

inline std::vector<double> random_imbalance(std::size_t n, unsigned seed) {  // m^3/s
  std::mt19937 rng(seed);
  std::normal_distribution<double> flow(0.0, 1e-6);
  std::vector<double> b(n);
  for (double& x : b) x = flow(rng);
  return b;
}

struct Solved {
  std::vector<double> p;
  int iterations = 0;
};
inline Solved solve(const Coefficients& c, PressureSolver solver, const KspChoice& ksp, const std::vector<double>& b,
             double rtol) {
  PressureCorrection pc;
  pc.build(c.grid, solver, ksp);
  pc.factorize(c.faces);
  Solved s;
  s.iterations = pc.solve(b, rtol, s.p);
  return s;
}

}  // namespace ovoid::fluid::ksp_test
