// Finite-volume solver of the volume-averaged gas equations (seed Eqs. 9-10
// with the pressure-gradient force moved to the gas side):
//   d(eps)/dt + div(eps u) = 0
//   d(rho eps u)/dt + div(rho eps u u) = -eps grad p - beta u + S + div(eps tau) + rho eps g
// on a staggered grid, SIMPLEC pressure correction, implicit Euler, implicit
// drag, laminar or standard k-epsilon effective viscosity.
// See docs/fluid-solvers.md for the discretisation and boundary conditions.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "k_epsilon.hpp"
#include "mac_grid.hpp"
#include "momentum.hpp"
#include "ovoid/fluid.hpp"
#include "ovoid/schedule.hpp"
#include "pressure_correction.hpp"

namespace ovoid::fluid {

class FvmSolver : public FluidSolver {
 public:
  static void declare(ParamSpecs& specs);
  FvmSolver(const ParamSet& params, const PluginContext& ctx);

  GridRequest grid() const override { return request_; }
  void initialise(const FluidContext& ctx, CellStore& cells) override;
  void advance(const FluidContext& ctx, CellStore& cells, double dt) override;
  void reset_porosity_history(const CellStore& cells) override;
  void monitors(const CellStore& cells, Figures& out) const override;
  double porosity_floor() const override { return porosity_floor_; }
  void report(Figures& out) const override;
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;

  // For tests and writers: the staggered fields.
  const MacGrid& mac() const { return grid_; }
  const FaceField& faces(int d) const { return faces_[d]; }
  const KEpsilon* turbulence() const { return turbulence_.get(); }
  const PressureCorrection& pressure_correction() const { return pressure_correction_; }
  // Wall time spent since construction, s (for benchmarks: where a step's time goes).
  struct Cost {
    double momentum = 0;         // assembling and sweeping the momentum predictors
    double pressure_matrix = 0;  // setting the pressure-correction matrix (and factorising it)
    double pressure_solve = 0;   // solving for p' (with KSP: also the preconditioner set-up)
    double step = 0;             // whole advance() calls
  };
  const Cost& cost() const { return cost_; }

 private:
  struct Settings {  // from the parameters (defaults in declare())
    int max_iterations = 0;
    double tolerance = 0;
    double relax_velocity = 0, relax_pressure = 0;
    int momentum_sweeps = 0;
    Convection convection = Convection::hybrid;
    PressureSolver pressure_solver = PressureSolver::automatic;
#ifdef OVOID_HAVE_PETSC
    KspChoice ksp;
#endif
  };
  void check_cells(const CellStore& cells) const;
  void start_from_plug_flow(const FluidContext& ctx, const CellStore& cells);
  void update_viscosity(const CellStore& cells, double mu);
  double reference_flow(double U, double dt) const;
  MomentumInput momentum_input(const FluidContext& ctx, double dt, bool update_d) const;
  void predict_momentum(const FluidContext& ctx, double dt, bool update_d);
  void correct(const std::vector<double>& correction);
  int iterate(const FluidContext& ctx, double U, double dt);

  GridRequest request_;
  Settings settings_;
  TimeSchedule inlet_;
  double porosity_floor_;  // -
  std::unique_ptr<KEpsilon> turbulence_;  // null: laminar

  MacGrid grid_;
  std::array<FaceField, 3> faces_;
  MomentumEquations momentum_;
  PressureCorrection pressure_correction_;
  std::vector<double> pressure_, correction_, imbalance_;  // per cell
  std::vector<double> eps_now_, eps_old_;                   // cell porosity, -
  std::vector<double> eps_mu_, eps_mu_wall_;                // eps mu_e, eps mu_wall, Pa s
  bool history_unset_ = true;  // no porosity at initialise(): see start_from_plug_flow

  // Monitors of the last step.
  double superficial_velocity_ = 0, inlet_pressure_ = 0, outlet_flow_ = 0;
  double mass_balance_error_ = 0, outer_residual_ = 0;
  double gas_density_ = 0, gravity_z_ = 0, height_ = 0, inlet_area_ = 0;  // kg/m^3, m/s^2, m, m^2
  int iterations_ = 0, linear_iterations_ = 0;
  long long steps_ = 0, total_iterations_ = 0;
  double worst_mass_balance_error_ = 0;
  Cost cost_;
};

}  // namespace ovoid::fluid
