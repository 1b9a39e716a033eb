#include "k_epsilon.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "../common/state_io.hpp"
#include "ovoid/errors.hpp"

namespace ovoid::fluid {

namespace {
constexpr double C_mu = 0.09, C1 = 1.44, C2 = 1.92, C3 = 1.2, sigma_k = 1.0, sigma_e = 1.3;
constexpr double kappa = 0.41, E_wall = 9.793, y_plus_laminar = 11.225;
const double C_mu_14 = std::sqrt(std::sqrt(C_mu)), C_mu_34 = C_mu_14 * C_mu_14 * C_mu_14;
constexpr double k_floor = 1e-12, e_floor = 1e-14;  // keep mu_t finite in quiescent gas
using Ijk = std::array<int, 3>;
Ijk shifted(Ijk c, int d, int by) {
  c[d] += by;
  return c;
}
double hybrid(double outward_flux, double diffusion) {
  return std::max({-outward_flux, diffusion - 0.5 * outward_flux, 0.0});
}
}  // namespace

void KEpsilon::declare(ParamSpecs& specs) {
  specs.push_back(real("turbulence_intensity", "0.05", "-",
                       "k-epsilon inlet turbulence intensity I: k_in = 1.5 (I u_in)^2").range(0, 1));
  specs.push_back(real("turbulence_length", "auto", "m",
                       "k-epsilon inlet dissipation length l: e_in = C_mu^0.75 k_in^1.5 / l "
                       "(auto: 0.07 x domain width)").positive().allow_auto());
}

KEpsilon::KEpsilon(const ParamSet& params) : intensity_(params.real("turbulence_intensity")) {
  if (!(intensity_ >= 0 && intensity_ <= 1))
    throw std::invalid_argument("[" + params.section() + "] turbulence_intensity must lie in [0, 1]");
  if (!params.is_auto("turbulence_length")) {
    length_ = params.real("turbulence_length");
    if (!(length_ > 0) || !std::isfinite(length_))
      throw std::invalid_argument("[" + params.section() + "] turbulence_length must be > 0 m or auto");
  }
}

KEpsilon::Inlet KEpsilon::inlet_values(double u) const {
  Inlet in;
  in.k = std::max(1.5 * intensity_ * intensity_ * u * u, k_floor);
  in.e = std::max(C_mu_34 * in.k * std::sqrt(in.k) / length_, e_floor);
  return in;
}

void KEpsilon::find_walls(const MacGrid& g) {
  const std::size_t n = g.cells();
  wall_distance_.assign(n, 0.0);
  wall_normal_.assign(n, 0);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Ijk c{i, j, k};
        for (int d = 0; d < 2; ++d) {
          if (!g.solved(d) || (c[d] != 0 && c[d] != g.n[d] - 1)) continue;
          const double y = 0.5 * g.h[d];
          double& w = wall_distance_[g.cell(c)];
          if (w == 0 || y < w) { w = y; wall_normal_[g.cell(c)] = d; }
        }
      }
}

void KEpsilon::initialise(const MacGrid& g, const CellStore& cells, const FluidContext& ctx, double U) {
  max_length_ = cells.hi.x - cells.lo.x;
  if (!g.slot) max_length_ = std::min(max_length_, cells.hi.y - cells.lo.y);
  if (length_ == 0) length_ = 0.07 * max_length_;
  const std::size_t n = g.cells();
  const Inlet in = inlet_values(U / cells.porosity[0]);
  k_.assign(n, in.k);
  e_.assign(n, in.e);
  mu_t_.assign(n, 0.0);
  mu_wall_.assign(n, ctx.gas_viscosity);
  G_.assign(n, 0.0);
  fixed_e_.assign(n, 0);
  aP_.assign(n, 0.0);
  b_.assign(n, 0.0);
  a_.assign(n, {});
  find_walls(g);
  update_viscosity(ctx);
}

// G = mu_t 2 S_d:S_d from central differences of the cell-centre velocity
// (one-sided at the domain edges; wall cells are overwritten by the wall law).
void KEpsilon::production(const MacGrid& g, const CellStore& cells) {
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Ijk c{i, j, k};
        double grad[3][3] = {};  // grad[a][b] = d u_a / d x_b
        for (int b = 0; b < 3; ++b) {
          const Ijk lo = shifted(c, b, -1), hi = shifted(c, b, 1);
          const bool has_lo = g.inside(lo), has_hi = g.inside(hi);
          if (!has_lo && !has_hi) continue;
          const Vec3 ul = cells.gas_velocity[g.cell(has_lo ? lo : c)];
          const Vec3 uh = cells.gas_velocity[g.cell(has_hi ? hi : c)];
          const double span = (has_lo && has_hi ? 2.0 : 1.0) * g.h[b];
          for (int a = 0; a < 3; ++a) grad[a][b] = (uh[a] - ul[a]) / span;
        }
        // Deviatoric strain only: the interstitial velocity is not
        // divergence-free where the porosity varies, and that dilatation is
        // flow through pores, not a source of turbulence.
        const double div = (grad[0][0] + grad[1][1] + grad[2][2]) / 3.0;
        double ss = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) {
            const double s_ab = 0.5 * (grad[a][b] + grad[b][a]) - (a == b ? div : 0.0);
            ss += 2.0 * s_ab * s_ab;
          }
        const std::size_t P = g.cell(c);
        G_[P] = mu_t_[P] * ss;
      }
}

void KEpsilon::wall_treatment(const CellStore& cells, const FluidContext& ctx) {
  const double rho = ctx.gas_density, mu = ctx.gas_viscosity;
  for (std::size_t P = 0; P < k_.size(); ++P) {
    fixed_e_[P] = 0;
    mu_wall_[P] = mu;
    const double y = wall_distance_[P];
    if (y == 0) continue;
    Vec3 u = cells.gas_velocity[P];
    u[wall_normal_[P]] = 0;
    const double u_tan = norm(u), u_tau = C_mu_14 * std::sqrt(k_[P]);
    const double y_plus = rho * u_tau * y / mu;
    if (y_plus > y_plus_laminar) {
      mu_wall_[P] = rho * kappa * u_tau * y / std::log(E_wall * y_plus);
      const double tau_w = mu_wall_[P] * u_tan / y;
      G_[P] = tau_w * u_tau / (kappa * y);
    }
    fixed_e_[P] = 1;
  }
  wall_dissipation();
}

// Wall cells: e from the log-law equilibrium, e = C_mu^(3/4) k^(3/2) / (kappa y);
// set again after k is solved so mu_t of a wall cell never sees a stale e.
void KEpsilon::wall_dissipation() {
  for (std::size_t P = 0; P < k_.size(); ++P)
    if (fixed_e_[P])
      e_[P] = std::max(C_mu_34 * k_[P] * std::sqrt(k_[P]) / (kappa * wall_distance_[P]), e_floor);
}

// Eddies cannot be larger than the domain: e >= C_mu^(3/4) k^(3/2) / l_max.
void KEpsilon::limit_length_scale() {
  for (std::size_t P = 0; P < k_.size(); ++P)
    e_[P] = std::max(e_[P], C_mu_34 * k_[P] * std::sqrt(k_[P]) / max_length_);
}

void KEpsilon::solve(const MacGrid& g, const std::array<FaceField, 3>& faces, const CellStore& cells,
                     const FluidContext& ctx, const std::vector<double>& eps_old, double dt,
                     double inlet, bool dissipation_equation, std::vector<double>& phi) {
  const double rho = ctx.gas_density, mu = ctx.gas_viscosity;
  const double sigma = dissipation_equation ? sigma_e : sigma_k;
  auto gamma = [&](std::size_t P) { return cells.porosity[P] * (mu + mu_t_[P] / sigma); };
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Ijk c{i, j, k};
        const std::size_t P = g.cell(c);
        const double V = g.volume, aP0 = rho * eps_old[P] * V / dt;
        const double ratio = e_[P] / k_[P];
        double aP = aP0, b = aP0 * phi[P];
        // Drag damping by particles that do not follow the gas fluctuations:
        // -2 beta k in k and -C3 (e/k) 2 beta k in e (Elghobashi & Abou-Arab 1983).
        const double damping = 2.0 * cells.drag_beta[P] * V;
        if (dissipation_equation) {
          b += cells.porosity[P] * C1 * ratio * G_[P] * V;
          aP += cells.porosity[P] * C2 * rho * ratio * V + C3 * damping;
        } else {
          b += cells.porosity[P] * G_[P] * V;
          aP += cells.porosity[P] * rho * ratio * V + damping;  // dissipation implicit in k
        }
        for (int d = 0; d < 3; ++d) {
          a_[P][2 * d] = a_[P][2 * d + 1] = 0;
          if (!g.solved(d)) continue;
          for (int up = 0; up < 2; ++up) {
            const Ijk nb = shifted(c, d, up ? 1 : -1);
            const double F = (up ? 1 : -1) * rho * faces[d].flux(g.face(d, up ? nb : c), g.area[d]);
            if (g.inside(nb)) {
              const double D = 0.5 * (gamma(P) + gamma(g.cell(nb))) * g.area[d] / g.h[d];
              a_[P][2 * d + up] = hybrid(F, D);
              aP += a_[P][2 * d + up];
            } else if (d == 2 && !up) {  // inlet: prescribed value at the face
              const double ab = gamma(P) * g.area[d] / (0.5 * g.h[d]) + std::max(-F, 0.0);
              aP += ab;
              b += ab * inlet;
            }  // walls: no flux of k (and e is fixed there); outlet: zero gradient
          }
        }
        aP_[P] = aP;
        b_[P] = b;
      }
  auto update = [&](int i, int j, int k) {
    const Ijk c{i, j, k};
    const std::size_t P = g.cell(c);
    if (dissipation_equation && fixed_e_[P]) return;
    double sum = b_[P];
    for (int d = 0; d < 3; ++d)
      for (int up = 0; up < 2; ++up)
        if (a_[P][2 * d + up] != 0) sum += a_[P][2 * d + up] * phi[g.cell(shifted(c, d, up ? 1 : -1))];
    phi[P] = std::max(sum / aP_[P], dissipation_equation ? e_floor : k_floor);
  };
  for (int sweep = 0; sweep < 4; ++sweep) {
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) update(i, j, k);
    for (int k = g.n[2]; k-- > 0;)
      for (int j = g.n[1]; j-- > 0;)
        for (int i = g.n[0]; i-- > 0;) update(i, j, k);
  }
}

void KEpsilon::update_viscosity(const FluidContext& ctx) {
  for (std::size_t P = 0; P < k_.size(); ++P) {
    mu_t_[P] = ctx.gas_density * C_mu * k_[P] * k_[P] / e_[P];
    if (!std::isfinite(mu_t_[P]))
      throw RunError("k-epsilon: turbulent viscosity is not finite in cell " + std::to_string(P) +
                     "; reduce the coupling interval or use viscosity_model = laminar");
  }
}

void KEpsilon::advance(const MacGrid& g, const std::array<FaceField, 3>& faces, const CellStore& cells,
                       const FluidContext& ctx, const std::vector<double>& eps_old, double dt,
                       double U) {
  const Inlet in = inlet_values(U / cells.porosity[0]);
  production(g, cells);
  wall_treatment(cells, ctx);
  solve(g, faces, cells, ctx, eps_old, dt, in.k, false, k_);
  wall_dissipation();
  solve(g, faces, cells, ctx, eps_old, dt, in.e, true, e_);
  limit_length_scale();
  update_viscosity(ctx);
}

double KEpsilon::max_turbulent_viscosity() const {
  return mu_t_.empty() ? 0.0 : *std::max_element(mu_t_.begin(), mu_t_.end());
}

void KEpsilon::save_state(std::ostream& out) const {
  for (const auto* v : {&k_, &e_, &mu_t_, &mu_wall_}) state::put(out, *v);
}

void KEpsilon::load_state(std::istream& in) {
  for (auto* v : {&k_, &e_, &mu_t_, &mu_wall_}) state::get(in, *v);
}

}  // namespace ovoid::fluid
