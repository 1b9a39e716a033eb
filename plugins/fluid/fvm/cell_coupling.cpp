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

void load_faces(const CellStore& cells, double density, Vec3 gravity,
                std::array<FaceField, 3>& faces) {
  for (int d = 0; d < 3; ++d) {
    FaceField& F = faces[d];
    for (std::size_t f = 0; f < F.u.size(); ++f) {
      double eps = 0, beta_per_eps2 = 0, s_per_eps = 0;
      int count = 0;
      for (std::ptrdiff_t c : {F.low_cell[f], F.up_cell[f]}) {
        if (c < 0) continue;
        const auto i = static_cast<std::size_t>(c);
        const double e = cells.porosity[i];
        eps += e;
        beta_per_eps2 += cells.drag_beta[i] / (e * e);
        s_per_eps += cells.drag_solid_momentum[i][d] / e;
        ++count;
      }
      F.eps[f] = eps / count;
      F.beta[f] = F.eps[f] * F.eps[f] * beta_per_eps2 / count;
      F.source[f] = F.eps[f] * s_per_eps / count + density * F.eps[f] * gravity[d];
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
// face carries no pressure difference (walls, inlet), so callers fall back.
double face_gradient(const MacGrid& g, int d, const Ijk& ijk, const std::vector<double>& p) {
  if (g.is_outlet(d, ijk)) return (0.0 - p[g.cell(below(ijk, d))]) / (0.5 * g.h[d]);
  if (g.fixed(d, ijk)) return std::nan("");
  return (p[g.cell(ijk)] - p[g.cell(below(ijk, d))]) / g.h[d];
}
double cell_gradient(const MacGrid& g, int d, const Ijk& c, const std::vector<double>& p) {
  const double lo = face_gradient(g, d, c, p), hi = face_gradient(g, d, above(c, d), p);
  if (std::isnan(lo) && std::isnan(hi)) return 0.0;  // one cell between walls: no gradient
  if (std::isnan(lo)) return hi;
  if (std::isnan(hi)) return lo;
  return 0.5 * (lo + hi);
}
}  // namespace

CellOutput write_cells(const MacGrid& g, const std::array<FaceField, 3>& faces,
                       const std::vector<double>& p, CellStore& cells) {
  CellOutput out;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Ijk c{i, j, k};
        const std::size_t P = g.cell(c);
        Vec3 u, grad;
        for (int d = 0; d < 3; ++d) {
          grad[d] = cell_gradient(g, d, c, p);  // 0 across the unresolved slot depth
          if (!g.solved(d)) continue;
          const double q = faces[d].eps[g.face(d, c)] * faces[d].u[g.face(d, c)] +
                           faces[d].eps[g.face(d, above(c, d))] * faces[d].u[g.face(d, above(c, d))];
          u[d] = 0.5 * q / cells.porosity[P];
        }
        cells.gas_velocity[P] = u;
        cells.pressure[P] = p[P];
        cells.pressure_gradient[P] = grad;
        if (k == 0) out.inlet_pressure += p[P] - 0.5 * g.h[2] * grad.z;
      }
  out.inlet_pressure /= static_cast<double>(g.n[0]) * g.n[1];
  return out;
}

}  // namespace ovoid::fluid
