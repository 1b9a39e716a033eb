// Standard k-epsilon model (Launder & Spalding 1974) for the effective gas
// viscosity mu_e = mu + mu_t of the volume-averaged equations, as the seed uses
// (Zhou et al. 2009):
//   d(rho eps k)/dt + div(rho eps u k) = div(eps (mu + mu_t/sigma_k) grad k) + eps (G - rho e)
//                                        - 2 beta k
//   d(rho eps e)/dt + div(rho eps u e) = div(eps (mu + mu_t/sigma_e) grad e)
//                                        + eps (e/k) (C1 G - C2 rho e) - C3 (e/k) 2 beta k
//   mu_t = rho C_mu k^2 / e,  G = mu_t 2 S_d:S_d (deviatoric strain rate),
// C_mu = 0.09, C1 = 1.44, C2 = 1.92, sigma_k = 1.0, sigma_e = 1.3; the drag
// terms (C3 = 1.2, Elghobashi & Abou-Arab 1983) damp gas turbulence by
// particles too heavy to follow it (gas-particle covariance neglected). Cell-centred,
// advanced once per fluid step with the converged velocities (mu_t lags one
// step). Walls: log-law wall functions (kappa = 0.41, E = 9.793) setting the
// wall shear, the production and the dissipation of the wall cells. Inlet:
// k = 1.5 (I u)^2, e = C_mu^(3/4) k^(3/2) / l. Outlet: zero gradient. The
// turbulent length scale C_mu^(3/4) k^(3/2) / e is capped at the domain width.
#pragma once
#include <array>
#include <iosfwd>
#include <vector>

#include "mac_grid.hpp"
#include "ovoid/cells.hpp"
#include "ovoid/fluid.hpp"
#include "ovoid/params.hpp"

namespace ovoid::fluid {

class KEpsilon {
 public:
  static void declare(ParamSpecs& specs);
  explicit KEpsilon(const ParamSet& params);

  void initialise(const MacGrid& g, const CellStore& cells, const FluidContext& ctx, double U);
  // One implicit step of k and e; throws ovoid::RunError if they turn non-finite.
  void advance(const MacGrid& g, const std::array<FaceField, 3>& faces, const CellStore& cells,
               const FluidContext& ctx, const std::vector<double>& eps_old, double dt, double U);

  const std::vector<double>& turbulent_viscosity() const { return mu_t_; }  // Pa s
  const std::vector<double>& wall_viscosity() const { return mu_wall_; }    // Pa s (wall cells)
  const std::vector<double>& kinetic_energy() const { return k_; }          // m^2/s^2
  const std::vector<double>& dissipation() const { return e_; }             // m^2/s^3
  double max_turbulent_viscosity() const;
  void save_state(std::ostream& out) const;
  void load_state(std::istream& in);

 private:
  struct Inlet { double k = 0, e = 0; };
  Inlet inlet_values(double u) const;
  void find_walls(const MacGrid& g);
  void production(const MacGrid& g, const CellStore& cells);
  void wall_treatment(const CellStore& cells, const FluidContext& ctx);
  void solve(const MacGrid& g, const std::array<FaceField, 3>& faces, const CellStore& cells,
             const FluidContext& ctx, const std::vector<double>& eps_old, double dt, double inlet,
             bool dissipation_equation, std::vector<double>& phi);
  void wall_dissipation();
  void limit_length_scale();
  void update_viscosity(const FluidContext& ctx);

  double intensity_ = 0.05;   // inlet turbulence intensity, -
  double length_ = 0;         // inlet dissipation length, m (0: 0.07 x domain width)
  double max_length_ = 1;     // largest eddy: the domain width across the flow, m
  std::vector<double> k_, e_, mu_t_, mu_wall_, G_;
  std::vector<double> wall_distance_;  // y_P of the nearest no-slip wall, 0: not a wall cell
  std::vector<int> wall_normal_;       // its direction (0 = x, 1 = y)
  std::vector<unsigned char> fixed_e_; // wall cells: e set by the wall function
  std::vector<double> aP_, b_;
  std::vector<std::array<double, 6>> a_;
};

}  // namespace ovoid::fluid
