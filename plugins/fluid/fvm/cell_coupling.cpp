#include "cell_coupling.hpp"

#include <cmath>

namespace ovoid::fluid {

namespace {
using Ijk = std::array<int, 3>;
Ijk below(Ijk c, int d) {
  c[d] -= 1;
  return c;
}
Ijk above(Ijk c, int d) {
  c[d] += 1;
  return c;
}
}  // namespace

double face_porosity(const CellStore& cells, const FaceField& F, std::size_t f) {
  double eps = 0;
  int count = 0;
  for (std::ptrdiff_t c : {F.low_cell[f], F.up_cell[f]})
    if (c >= 0) {
      eps += cells.porosity[static_cast<std::size_t>(c)];
      ++count;
    }
  return eps / count;
}

void load_faces(const CellStore& cells, double density, Vec3 gravity,
                std::array<FaceField, 3>& faces) {
  for (int d = 0; d < 3; ++d) {
    FaceField& F = faces[d];
    for (std::size_t f = 0; f < F.u.size(); ++f) {
      double beta_per_eps = 0, s = 0;
      int count = 0;
      for (std::ptrdiff_t c : {F.low_cell[f], F.up_cell[f]}) {
        if (c < 0) continue;
        const auto i = static_cast<std::size_t>(c);
        beta_per_eps += cells.drag_beta[i] / cells.porosity[i];
        s += cells.drag_solid_momentum[i][d];
        ++count;
      }
      F.eps[f] = face_porosity(cells, F, f);
      F.beta[f] = F.eps[f] * beta_per_eps / count;
      F.source[f] = s / count + density * F.eps[f] * gravity[d];
    }
  }
}

void set_inlet(const MacGrid& g, double U, FaceField& w) {
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) {
      const std::size_t f = g.face(2, {i, j, 0});
      w.u[f] = U / w.eps[f];
    }
}

double continuity_imbalance(const MacGrid& g, const std::array<FaceField, 3>& faces,
                            const std::vector<double>& eps_now, const std::vector<double>& eps_old,
                            double dt, std::vector<double>& imbalance) {
  double total = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Ijk c{i, j, k};
        const std::size_t P = g.cell(c);
        double r = (eps_now[P] - eps_old[P]) * g.volume / dt;
        for (int d = 0; d < 3; ++d) {
          if (!g.solved(d)) continue;
          r += faces[d].flux(g.face(d, above(c, d)), g.area[d]) - faces[d].flux(g.face(d, c), g.area[d]);
        }
        imbalance[P] = r;
        total += std::fabs(r);
      }
  return total;
}

double outlet_flow(const MacGrid& g, const FaceField& w) {
  double q = 0;
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) q += w.flux(g.face(2, {i, j, g.n[2]}), g.area[2]);
  return q;
}

namespace {
// Pressure gradient on the face of direction d at ijk (Pa/m); NaN where the
// face carries no pressure difference (walls), so callers fall back.
double face_gradient(const MacGrid& g, int d, const Ijk& ijk, const std::vector<double>& p) {
  if (g.is_outlet(d, ijk)) return (0.0 - p[g.cell(below(ijk, d))]) / (0.5 * g.h[d]);
  if (g.fixed(d, ijk)) return std::nan("");
  return (p[g.cell(ijk)] - p[g.cell(below(ijk, d))]) / g.h[d];
}
double cell_gradient(double lo, double hi) {
  if (std::isnan(lo) && std::isnan(hi)) return 0.0;  // one cell between walls: no gradient
  if (std::isnan(lo)) return hi;
  if (std::isnan(hi)) return lo;
  return 0.5 * (lo + hi);
}
// Momentum balance dp/dz = (-beta u + S_z) / eps + rho g_z of drag and gravity
// alone, at a z-face and in the lower half of an inlet cell.
double drag_balance(const FaceField& w, std::size_t f) {
  return (-w.beta[f] * w.u[f] + w.source[f]) / w.eps[f];  // source holds rho eps g
}
double drag_balance(const CellStore& cells, std::size_t P, double u_in, double density, double gz) {
  return (-cells.drag_beta[P] * u_in + cells.drag_solid_momentum[P].z) / cells.porosity[P] + density * gz;
}
// The lower half of an inlet cell has no momentum control volume. Its
// gradient is the face above's, with that face's drag balance swapped for the
// half-cell's own: the gas there pushes the particles as hard as they hold it
// back, while viscous and inertial parts are carried over.
double inlet_gradient(const MacGrid& g, const FaceField& w, const CellStore& cells, const Ijk& c,
                      double g_above, double density, double gz) {
  const std::size_t f_in = g.face(2, c), f_above = g.face(2, above(c, 2));
  return g_above + drag_balance(cells, g.cell(c), w.u[f_in], density, gz) - drag_balance(w, f_above);
}
}  // namespace

CellOutput write_cells(const MacGrid& g, const std::array<FaceField, 3>& faces,
                       const std::vector<double>& p, double density, double gravity_z, CellStore& cells) {
  CellOutput out;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Ijk c{i, j, k};
        const std::size_t P = g.cell(c);
        Vec3 u, grad;
        for (int d = 0; d < 3; ++d) {
          const double hi = face_gradient(g, d, above(c, d), p);
          const double lo = d == 2 && k == 0 ? inlet_gradient(g, faces[2], cells, c, hi, density, gravity_z)
                                             : face_gradient(g, d, c, p);
          grad[d] = cell_gradient(lo, hi);  // 0 across the slot depth
          if (d == 2 && k == 0) out.inlet_pressure += p[P] - 0.5 * g.h[2] * lo;
          if (!g.solved(d)) continue;
          const double q = faces[d].eps[g.face(d, c)] * faces[d].u[g.face(d, c)] +
                           faces[d].eps[g.face(d, above(c, d))] * faces[d].u[g.face(d, above(c, d))];
          u[d] = 0.5 * q / cells.porosity[P];
        }
        cells.gas_velocity[P] = u;
        cells.pressure[P] = p[P];
        cells.pressure_gradient[P] = grad;
      }
  out.inlet_pressure /= static_cast<double>(g.n[0]) * g.n[1];
  return out;
}

}  // namespace ovoid::fluid
