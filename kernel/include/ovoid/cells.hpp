// The fluid grid: a structured box of nx * ny * nz cells, cell-centred fields.
// ny = 1 is the seed's slot model (2D CFD, 3D DEM): the single cell layer
// spans the bed thickness. Allocated only when the scene has a fluid.
#pragma once
#include <cstddef>
#include <vector>

#include "ovoid/vec3.hpp"

namespace ovoid {

class CellStore {
 public:
  CellStore() = default;
  CellStore(int nx, int ny, int nz, Vec3 lo, Vec3 hi);

  int nx = 0, ny = 0, nz = 0;
  Vec3 lo, hi;       // domain corners, m
  Vec3 spacing;      // cell size dx, dy, dz, m
  double cell_volume = 0;  // dV, m^3

  // Index of cell (i, j, k): i fastest.
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(nx) * (static_cast<std::size_t>(j) +
                                           static_cast<std::size_t>(ny) * static_cast<std::size_t>(k));
  }
  std::size_t size() const { return porosity.size(); }
  Vec3 centre(int i, int j, int k) const;

  // Written by the coupling phase (particles -> cells):
  std::vector<double> porosity;          // epsilon_f, -
  std::vector<double> drag_beta;         // sum K_i / dV: implicit drag, kg/(m^3 s)
  std::vector<Vec3> drag_solid_momentum; // sum K_i v_i / dV, N/m^3 (explicit part)
  std::vector<double> solid_fraction_raw;// 1 - porosity before clamping/smoothing
  // Written by the fluid solver:
  std::vector<Vec3> gas_velocity;        // interstitial gas velocity u, m/s
  std::vector<double> pressure;          // p relative to the outlet (gas weight included), Pa
  std::vector<Vec3> pressure_gradient;   // grad p at the cell centre, Pa/m
};

}  // namespace ovoid
