#include "momentum.hpp"

#include <algorithm>

namespace ovoid::fluid {

namespace {
using Ijk = std::array<int, 3>;
Ijk shifted(Ijk c, int e, int by) {
  c[e] += by;
  return c;
}

// Links of the sides normal to d itself: the control-volume side is at the
// centre of the cell below (lower) or above (upper) the face.
MomentumLink along_link(const MacGrid& g, int d, const Ijk& f, bool upper) {
  MomentumLink l;
  l.sign = upper ? 1 : -1;
  if (upper && g.is_outlet(d, f)) return l;  // zero-gradient outflow
  const Ijk c = upper ? f : shifted(f, d, -1);
  const Ijk nb = shifted(f, d, upper ? 1 : -1);
  l.kind = MomentumLink::face;
  l.neighbour = g.face(d, nb);
  l.flux_dir = d;
  l.flux_faces = {static_cast<std::ptrdiff_t>(g.face(d, f)), static_cast<std::ptrdiff_t>(l.neighbour)};
  l.cells[0] = static_cast<std::ptrdiff_t>(g.cell(c));
  l.area = g.area[d];
  l.area_over_distance = g.area[d] / g.h[d];
  return l;
}

// Links of the sides normal to e != d: the control-volume side is an edge of
// the two cells sharing the face; fluxes and eps mu are averaged over them.
MomentumLink cross_link(const MacGrid& g, int d, int e, const Ijk& f, bool upper, double fraction) {
  MomentumLink l;
  l.sign = upper ? 1 : -1;
  if (!g.solved(e)) return l;  // slot model: front/back walls not resolved
  const Ijk lower_cell = shifted(f, d, -1);
  const std::array<Ijk, 2> pair{lower_cell, f};
  l.flux_dir = e;
  int used = 0;
  for (int q = 0; q < 2; ++q) {
    if (!g.inside(pair[q])) continue;
    l.flux_faces[q] = static_cast<std::ptrdiff_t>(g.face(e, upper ? shifted(pair[q], e, 1) : pair[q]));
    l.cells[used++] = static_cast<std::ptrdiff_t>(g.cell(pair[q]));
  }
  const Ijk nb = shifted(f, e, upper ? 1 : -1);
  const bool has_neighbour = nb[e] >= 0 && nb[e] < g.n[e];
  const double area = g.area[e] * fraction;
  l.area = area;
  if (has_neighbour) {
    l.kind = MomentumLink::face;
    l.neighbour = g.face(d, nb);
    for (int q = 0; q < 2; ++q) {
      const Ijk c = shifted(pair[q], e, upper ? 1 : -1);
      if (g.inside(pair[q]) && g.inside(c)) l.cells[used++] = static_cast<std::ptrdiff_t>(g.cell(c));
    }
    l.area_over_distance = area / g.h[e];
  } else if (e == 2) {
    l.kind = upper ? MomentumLink::open : MomentumLink::inlet;  // gas enters without swirl
    l.area_over_distance = area / (0.5 * g.h[e]);
  } else {
    l.kind = MomentumLink::wall;
    l.area_over_distance = area / (0.5 * g.h[e]);
  }
  return l;
}

double coefficient(double outward_flux, double diffusion, Convection scheme) {
  if (scheme == Convection::upwind) return diffusion + std::max(-outward_flux, 0.0);
  return std::max({-outward_flux, diffusion - 0.5 * outward_flux, 0.0});  // Spalding's hybrid
}
}  // namespace

void MomentumEquations::build(const MacGrid& g) {
  for (int d = 0; d < 3; ++d) {
    const std::size_t nf = g.faces(d);
    links_[d].assign(nf, {});
    neighbours_[d].assign(nf, {});
    diffusion_[d].assign(nf, {});
    eps_mu_area_[d].assign(nf, {});
    fraction_[d].assign(nf, 1.0);
    for (std::size_t f = 0; f < nf; ++f) {
      const Ijk ijk = g.face_ijk(d, f);
      if (g.fixed(d, ijk)) continue;
      fraction_[d][f] = g.is_outlet(d, ijk) ? 0.5 : 1.0;
      for (int e = 0; e < 3; ++e)
        for (int up = 0; up < 2; ++up)
          links_[d][f][2 * e + up] = e == d ? along_link(g, d, ijk, up == 1)
                                            : cross_link(g, d, e, ijk, up == 1, fraction_[d][f]);
      for (int s = 0; s < 6; ++s)
        neighbours_[d][f][s] = links_[d][f][s].kind == MomentumLink::face ? links_[d][f][s].neighbour : f;
    }
  }
}

double MomentumEquations::side_flux(const MomentumLink& l, const std::array<FaceField, 3>& faces,
                                    const MacGrid& g) const {
  double q = 0;
  for (std::ptrdiff_t ff : l.flux_faces)
    if (ff >= 0) q += 0.5 * faces[l.flux_dir].flux(static_cast<std::size_t>(ff), g.area[l.flux_dir]);
  return l.sign * q;
}

namespace {
double mean_eps_mu(const MomentumLink& l, const std::vector<double>& emu) {
  double sum = 0;
  int count = 0;
  for (std::ptrdiff_t c : l.cells)
    if (c >= 0) { sum += emu[static_cast<std::size_t>(c)]; ++count; }
  return count ? sum / count : 0.0;
}
}  // namespace

void MomentumEquations::prepare_viscous(const MomentumInput& in) {
  for (int d = 0; d < 3; ++d)
    for (std::size_t f = 0; f < links_[d].size(); ++f)
      for (int s = 0; s < 6; ++s) {
        const MomentumLink& l = links_[d][f][s];
        if (l.kind == MomentumLink::open) continue;
        const double emu = mean_eps_mu(l, *in.eps_mu);
        const double emu_wall = l.kind == MomentumLink::wall ? mean_eps_mu(l, *in.eps_mu_wall) : emu;
        diffusion_[d][f][s] = emu_wall * l.area_over_distance;
        eps_mu_area_[d][f][s] = emu * l.area;
      }
}

// Net outward flux of eps mu_e d u_e / d x_d over the sides of the control
// volume of face f (direction d): the (grad u)^T part of the stress. Along a
// wall u_e = 0, so that side carries none; the outlet side none (zero gradient).
double MomentumEquations::transposed_stress(int d, std::size_t f, const MomentumInput& in) const {
  const MacGrid& g = *in.grid;
  const auto& faces = *in.faces;
  double total = 0;
  for (int s = 0; s < 6; ++s) {
    const MomentumLink& l = links_[d][f][s];
    if (l.kind == MomentumLink::open || l.kind == MomentumLink::wall) continue;
    double dude = 0;  // d u_e / d x_d on this side
    if (s / 2 == d) {
      dude = l.sign * (faces[d].u[l.neighbour] - faces[d].u[f]) / g.h[d];
    } else {
      if (l.flux_faces[0] < 0 || l.flux_faces[1] < 0) continue;
      const auto& ue = faces[l.flux_dir].u;
      dude = (ue[static_cast<std::size_t>(l.flux_faces[1])] - ue[static_cast<std::size_t>(l.flux_faces[0])]) / g.h[d];
    }
    total += l.sign * eps_mu_area_[d][f][s] * dude;
  }
  return total;
}

void MomentumEquations::assemble(int d, const MomentumInput& in, FaceField& F) const {
  const MacGrid& g = *in.grid;
  for (std::size_t f = 0; f < F.u.size(); ++f) {
    F.a[f] = {};
    if (F.fixed[f]) {
      F.aP[f] = 1;
      F.b[f] = F.u[f];
      continue;  // d stays 0: no correction of a prescribed velocity
    }
    double aP = 0, b = 0;
    for (int s = 0; s < 6; ++s) {
      const MomentumLink& l = links_[d][f][s];
      if (l.kind == MomentumLink::open) continue;
      const double c = coefficient(in.density * side_flux(l, *in.faces, g), diffusion_[d][f][s],
                                   in.convection);
      aP += c;  // wall and inlet sides: boundary velocity 0 (no-slip, no swirl)
      if (l.kind != MomentumLink::face) continue;
      if (F.fixed[l.neighbour]) b += c * F.u[l.neighbour];
      else F.a[f][s] = c;
    }
    const double V = g.volume * fraction_[d][f];
    const double aP0 = in.density * F.eps_old[f] * V / in.dt;
    const double p_low = (*in.pressure)[static_cast<std::size_t>(F.low_cell[f])];
    const double p_up = F.up_cell[f] < 0 ? 0.0 : (*in.pressure)[static_cast<std::size_t>(F.up_cell[f])];
    F.aP[f] = aP + aP0 + F.beta[f] * V;
    F.b[f] = b + aP0 * F.u_old[f] + F.source[f] * V - F.eps[f] * (p_up - p_low) * g.area[d] +
             transposed_stress(d, f, in);
    relax_free_face(f, g.area[d], in, F);
  }
}

void MomentumEquations::relax_free_face(std::size_t f, double area, const MomentumInput& in,
                                        FaceField& F) const {
  F.aP[f] /= in.relaxation;
  F.b[f] += (1 - in.relaxation) * F.aP[f] * F.u[f];
  if (!in.update_d) return;
  // SIMPLEC: neighbour corrections taken equal to this face's, so only the
  // part of a_P not balanced by free neighbours resists the pressure change.
  double free_sum = 0;
  for (double c : F.a[f]) free_sum += c;
  const double denom = std::max(F.aP[f] - free_sum, 1e-3 * F.aP[f]);
  F.d[f] = F.eps[f] * area / denom;  // u' = d (p'_low - p'_up)
}

void MomentumEquations::sweep(int d, FaceField& F, int sweeps) const {
  const std::size_t nf = F.u.size();
  auto update = [&](std::size_t f) {
    if (F.fixed[f]) return;
    double sum = F.b[f];
    const auto& nb = neighbours_[d][f];
    for (int s = 0; s < 6; ++s) sum += F.a[f][s] * F.u[nb[s]];  // a = 0 where no free neighbour
    F.u[f] = sum / F.aP[f];
  };
  for (int n = 0; n < sweeps; ++n) {
    for (std::size_t f = 0; f < nf; ++f) update(f);
    for (std::size_t f = nf; f-- > 0;) update(f);
  }
}

}  // namespace ovoid::fluid
