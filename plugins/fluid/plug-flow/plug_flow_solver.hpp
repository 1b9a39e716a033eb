// Prescribed one-dimensional gas flow through a fixed or fluidised bed: the
// reference model for fixed-bed tests and a cheap fluid for tall columns.
//
// The column is nz layers along z (nx = ny = 1). Per layer k, with the kernel's
// porosity eps_k, implicit drag beta_k and solid-momentum source S_k:
//   superficial flux   q(z) from continuity d(eps)/dt + dq/dz = 0, q(0) = U(t);
//   interstitial gas   u_k = (q_{k-1/2} + q_{k+1/2}) / (2 eps_k) along z;
//   pressure           eps_k dp/dz = -beta_k u_k + S_k,z - rho_f dq_k/dt + rho_f eps_k g_z,
// integrated from the outlet (p = 0) downwards. Convective acceleration and the
// viscous stress are neglected (plug flow). See docs/fluid-solvers.md.
#pragma once
#include <vector>

#include "ovoid/fluid.hpp"
#include "ovoid/schedule.hpp"

namespace ovoid::fluid {

class PlugFlow : public FluidSolver {
 public:
  static void declare(ParamSpecs& specs);
  PlugFlow(const ParamSet& params, const PluginContext& ctx);

  GridRequest grid() const override { return {1, 1, cells_z_}; }
  void initialise(const FluidContext& ctx, CellStore& cells) override;
  void advance(const FluidContext& ctx, CellStore& cells, double dt) override;
  // Inserted particles displace no gas: the layer fluxes stay, the new
  // porosity becomes the old one.
  void reset_porosity_history(const CellStore& cells) override { porosity_old_ = cells.porosity; }
  void monitors(const CellStore& cells, Figures& out) const override;
  double porosity_floor() const override { return porosity_floor_; }
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;

  const TimeSchedule& inlet() const { return inlet_; }

 private:
  void check_grid(const CellStore& cells) const;
  void update_fluxes(const CellStore& cells, double U, double dt);
  void integrate_pressure(const FluidContext& ctx, CellStore& cells, double dt);

  int cells_z_ = 30;
  TimeSchedule inlet_;
  double porosity_floor_;  // -
  std::vector<double> face_flux_;      // q at the nz+1 layer faces, m/s (superficial)
  std::vector<double> layer_flux_old_; // q at layer centres at the previous step, m/s
  std::vector<double> porosity_old_;   // eps at the previous step, -
  double inlet_pressure_ = 0;          // Pa, relative to the outlet
  double superficial_velocity_ = 0;    // U at the end of the last step, m/s
  double gas_density_ = 0, gravity_z_ = 0, height_ = 0;  // kg/m^3, m/s^2, m (last step)
  double mass_balance_error_ = 0;      // relative continuity residual, -
  bool history_unset_ = true;         // no porosity at initialise(): see advance()
};

}  // namespace ovoid::fluid
