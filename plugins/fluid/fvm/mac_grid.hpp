// Staggered (MAC) grid over the kernel's cells: pressure, porosity and
// turbulence at cell centres; each velocity component on the faces normal to
// it. Face (i, j, k) of direction d lies on the lower-d side of cell (i, j, k),
// so direction d has n_d + 1 faces along d. In the slot model (ny = 1) the
// y velocity is not solved: the front and back walls are not resolved.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "ovoid/cells.hpp"

namespace ovoid::fluid {

struct MacGrid {
  std::array<int, 3> n{};       // cells per direction
  std::array<double, 3> h{};    // cell size, m
  std::array<double, 3> area{}; // area of a face normal to d, m^2
  double volume = 0;            // cell volume, m^3
  bool slot = false;            // ny == 1: y velocity not solved

  explicit MacGrid(const CellStore& cells);
  MacGrid() = default;

  bool solved(int d) const { return !(slot && d == 1); }
  std::size_t cells() const { return static_cast<std::size_t>(n[0]) * n[1] * n[2]; }
  std::array<int, 3> face_dims(int d) const {
    std::array<int, 3> m = n;
    m[d] += 1;
    return m;
  }
  std::size_t faces(int d) const {
    if (!solved(d)) return 0;
    const auto m = face_dims(d);
    return static_cast<std::size_t>(m[0]) * m[1] * m[2];
  }
  std::size_t cell(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(n[0]) *
           (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(k));
  }
  std::size_t cell(const std::array<int, 3>& c) const { return cell(c[0], c[1], c[2]); }
  bool inside(const std::array<int, 3>& c) const {
    return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < n[0] && c[1] < n[1] && c[2] < n[2];
  }
  std::size_t face(int d, const std::array<int, 3>& f) const {
    const auto m = face_dims(d);
    return static_cast<std::size_t>(f[0]) + static_cast<std::size_t>(m[0]) *
           (static_cast<std::size_t>(f[1]) + static_cast<std::size_t>(m[1]) * static_cast<std::size_t>(f[2]));
  }
  std::array<int, 3> face_ijk(int d, std::size_t f) const {
    const auto m = face_dims(d);
    const int i = static_cast<int>(f % m[0]);
    const int j = static_cast<int>((f / m[0]) % m[1]);
    const int k = static_cast<int>(f / (static_cast<std::size_t>(m[0]) * m[1]));
    return {i, j, k};
  }
  // Boundary faces along d: walls (x, y), the inlet (z = lo) or the outlet (z = hi).
  bool is_lower_boundary(int d, const std::array<int, 3>& f) const { return f[d] == 0; }
  bool is_upper_boundary(int d, const std::array<int, 3>& f) const { return f[d] == n[d]; }
  bool is_outlet(int d, const std::array<int, 3>& f) const { return d == 2 && f[2] == n[2]; }
  // Velocity fixed on the face: walls and the inlet; the outlet is solved.
  bool fixed(int d, const std::array<int, 3>& f) const {
    return is_lower_boundary(d, f) || (is_upper_boundary(d, f) && !is_outlet(d, f));
  }
};

// Per-direction face fields (interstitial velocity, porosity, drag, sources,
// and the momentum coefficients of the current outer iteration).
struct FaceField {
  std::vector<double> u, u_old;     // interstitial velocity now / at time level n, m/s
  std::vector<double> eps, eps_old; // face porosity now / at time level n, -
  std::vector<double> beta;         // implicit drag, kg/(m^3 s)
  std::vector<double> source;       // S + rho eps g along d, N/m^3
  std::vector<double> aP, b, d;     // diagonal, source, pressure-correction coefficient
  std::vector<std::array<double, 6>> a;  // neighbour coefficients (sides -x,+x,-y,+y,-z,+z)
  std::vector<unsigned char> fixed;      // 1: velocity prescribed (wall, inlet)
  std::vector<std::ptrdiff_t> low_cell, up_cell;  // cells below/above along d (-1: none)
  // Sizes the fields for direction d of the grid and sets the face topology.
  void connect(const MacGrid& g, int d);
  // Volumetric flux through face f (m^3/s) with face area A.
  double flux(std::size_t f, double A) const { return eps[f] * u[f] * A; }
};

}  // namespace ovoid::fluid
