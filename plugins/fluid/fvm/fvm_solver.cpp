#include "fvm_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "../common/fluid_common.hpp"
#include "../common/state_io.hpp"
#include "cell_coupling.hpp"
#include "ovoid/errors.hpp"

namespace ovoid::fluid {

void FvmSolver::declare(ParamSpecs& specs) {
  specs.push_back(vec3("cells", "10,1,30", "-",
                       "cell counts nx,ny,nz over the domain (ny = 1: 2-D slot, one layer across "
                       "the bed thickness)").at_least(1));
  declare_inlet(specs);
  declare_porosity_floor(specs);
  specs.push_back(choice("viscosity_model", "k-epsilon", {"laminar", "k-epsilon"},
                         "effective viscosity mu_e: gas viscosity, or plus the standard k-epsilon "
                         "turbulent viscosity (Launder-Spalding, wall functions)"));
  specs.push_back(integer("iterations", "200", "maximum SIMPLEC outer iterations per fluid step")
                      .range(1, 100000));
  specs.push_back(real("tolerance", "1e-4", "-",
                       "relative continuity residual of the momentum predictor that ends the outer "
                       "iterations (residual flow / inlet plus porosity-change flow)")
                      .positive().range(0, 0.1));
  specs.push_back(real("relaxation_velocity", "0.7", "-", "under-relaxation of the momentum equations")
                      .positive().range(0, 1));
  specs.push_back(real("relaxation_pressure", "1.0", "-",
                       "under-relaxation of the pressure correction (SIMPLEC allows 1)")
                      .positive().range(0, 1));
  specs.push_back(integer("momentum_sweeps", "1",
                          "symmetric Gauss-Seidel sweeps of each momentum equation per outer iteration")
                      .range(1, 1000));
  specs.push_back(choice("convection", "hybrid", {"hybrid", "upwind"},
                         "convection scheme: Spalding's hybrid (central below cell Peclet 2) or upwind"));
#ifdef OVOID_HAVE_PETSC
  specs.push_back(choice("pressure_solver", "ksp", {"ksp", "auto", "direct", "cg"},
                         "pressure-correction solver: ksp (PETSc Krylov solver, pressure_ksp with "
                         "pressure_pc; PETSC_OPTIONS -pressure_... reach it), or Eigen's: direct "
                         "(sparse Cholesky), cg (conjugate gradients with incomplete Cholesky), auto "
                         "(direct up to 20000 cells, cg above)"));
  specs.push_back(choice("pressure_ksp", ksp_types().front(), ksp_types(),
                         "PETSc Krylov method of pressure_solver = ksp (cg for this symmetric "
                         "positive definite matrix; the others for experiments)"));
  specs.push_back(choice("pressure_pc", pc_types().front(), pc_types(),
                         "PETSc preconditioner of pressure_solver = ksp: hypre (BoomerAMG algebraic "
                         "multigrid), gamg (PETSc's algebraic multigrid), jacobi, sor, bjacobi "
                         "(block Jacobi, ILU per rank), icc (incomplete Cholesky, one rank), none"));
  specs.push_back(integer("pressure_pc_reuse", "1",
                          "fluid steps one preconditioner set-up of pressure_solver = ksp serves (1: "
                          "set up anew every step; a reused one that fails is set up anew)")
                      .range(1, 1000));
#else
  specs.push_back(choice("pressure_solver", "auto", {"auto", "direct", "cg"},
                         "pressure-correction solver: sparse Cholesky, conjugate gradients with "
                         "incomplete Cholesky, or auto (direct up to 20000 cells); this build has "
                         "no PETSc (OVOID_MPI off)"));
#endif
  KEpsilon::declare(specs);
}

namespace {
Convection parse_convection(const std::string& s) {
  return s == "upwind" ? Convection::upwind : Convection::hybrid;
}
PressureSolver parse_pressure_solver(const std::string& s) {
  if (s == "direct") return PressureSolver::direct;
  if (s == "cg") return PressureSolver::iterative;
  if (s == "ksp") return PressureSolver::ksp;
  return PressureSolver::automatic;
}
}  // namespace

FvmSolver::FvmSolver(const ParamSet& params, const PluginContext& ctx)
    : inlet_(parse_inlet(params)), porosity_floor_(params.real("porosity_floor")) {
  const std::string where = "[" + params.section() + "] ";
  const Vec3 n = params.vec3("cells");
  request_ = {positive_count(n.x, where + "cells nx"), positive_count(n.y, where + "cells ny"),
              positive_count(n.z, where + "cells nz")};
  settings_.max_iterations = static_cast<int>(params.integer("iterations"));
  settings_.tolerance = params.real("tolerance");
  settings_.relax_velocity = params.real("relaxation_velocity");
  settings_.relax_pressure = params.real("relaxation_pressure");
  settings_.momentum_sweeps = static_cast<int>(params.integer("momentum_sweeps"));
  settings_.convection = parse_convection(params.text("convection"));
  settings_.pressure_solver = parse_pressure_solver(params.text("pressure_solver"));
#ifdef OVOID_HAVE_PETSC
  settings_.ksp.ksp = params.text("pressure_ksp");
  settings_.ksp.pc = params.text("pressure_pc");
  settings_.ksp.pc_reuse_steps = static_cast<int>(params.integer("pressure_pc_reuse"));
#endif
  if (settings_.max_iterations < 1 || settings_.momentum_sweeps < 1)
    throw std::invalid_argument(where + "iterations and momentum_sweeps must be >= 1");
  if (!(settings_.tolerance > 0 && settings_.tolerance <= 0.1))
    throw std::invalid_argument(where + "tolerance must lie in (0, 0.1]");
  for (double a : {settings_.relax_velocity, settings_.relax_pressure})
    if (!(a > 0 && a <= 1))
      throw std::invalid_argument(where + "relaxation factors must lie in (0, 1], got " +
                                  figure(a));
  if (params.text("viscosity_model") == "k-epsilon")
    turbulence_ = std::make_unique<KEpsilon>(params);
  check_gas_properties(ctx.gas_density, ctx.gas_viscosity);
}

void FvmSolver::check_cells(const CellStore& cells) const {
  if (cells.nx != request_.nx || cells.ny != request_.ny || cells.nz != request_.nz)
    throw RunError("fvm: the cell store is " + std::to_string(cells.nx) + " x " +
                   std::to_string(cells.ny) + " x " + std::to_string(cells.nz) +
                   ", not the requested grid");
  for (std::size_t P = 0; P < cells.size(); ++P) {
    const double e = cells.porosity[P], b = cells.drag_beta[P];
    if (!(e > 0 && e <= 1) || !(b >= 0) || !std::isfinite(b) || !all_finite(cells.drag_solid_momentum[P])) {
      std::ostringstream o;
      o << "fvm: cell " << P << " has porosity " << e << ", drag " << b
        << "; porosity must lie in (0, 1] and drag be finite and >= 0 "
           "(check the porosity clamp of the couple phase and the drag law)";
      throw RunError(o.str());
    }
  }
}

void FvmSolver::initialise(const FluidContext& ctx, CellStore& cells) {
  require_gas_properties(ctx.gas_density, ctx.gas_viscosity, "fvm");
  check_cells(cells);
  grid_ = MacGrid(cells);
  for (int d = 0; d < 3; ++d) faces_[d].connect(grid_, d);
  momentum_.build(grid_);
#ifdef OVOID_HAVE_PETSC
  pressure_correction_.build(grid_, settings_.pressure_solver, settings_.ksp);
#else
  pressure_correction_.build(grid_, settings_.pressure_solver);
#endif
  const std::size_t n = grid_.cells();
  correction_.assign(n, 0.0);
  imbalance_.assign(n, 0.0);
  eps_mu_.assign(n, 0.0);
  eps_mu_wall_.assign(n, 0.0);
  height_ = cells.hi.z - cells.lo.z;
  inlet_area_ = grid_.area[2] * grid_.n[0] * grid_.n[1];

  start_from_plug_flow(ctx, cells);
  history_unset_ = porosity_unset(cells.porosity);
  pressure_.assign(n, 0.0);
  for (int k = 0; k < grid_.n[2]; ++k)  // hydrostatic gas as first guess
    for (int j = 0; j < grid_.n[1]; ++j)
      for (int i = 0; i < grid_.n[0]; ++i)
        pressure_[grid_.cell(i, j, k)] = ctx.gas_density * ctx.gravity.z * (cells.centre(i, j, k).z - cells.hi.z);
  if (turbulence_) turbulence_->initialise(grid_, cells, ctx, superficial_velocity_);
  inlet_pressure_ = write_cells(grid_, faces_, pressure_, ctx.gas_density, ctx.gravity.z, cells).inlet_pressure;
  gas_density_ = ctx.gas_density;
  gravity_z_ = ctx.gravity.z;
}

// Gas in plug flow through the bed as it is now, with no porosity history.
// If the porosity was filled only after initialise(), the first step starts
// from here again rather than see the whole bed appear within one dt.
void FvmSolver::start_from_plug_flow(const FluidContext& ctx, const CellStore& cells) {
  superficial_velocity_ = inlet_.at(ctx.time);
  eps_now_ = cells.porosity;
  eps_old_ = cells.porosity;
  load_faces(cells, ctx.gas_density, ctx.gravity, faces_);
  for (int d = 0; d < 3; ++d) {
    FaceField& F = faces_[d];
    F.eps_old = F.eps;
    for (std::size_t f = 0; f < F.u.size(); ++f) F.u[f] = d == 2 ? superficial_velocity_ / F.eps[f] : 0.0;
  }
}

// Inserted particles displace no gas: the new porosity becomes the old level
// too, and every face keeps its volume flux eps u, so the field that satisfied
// continuity before still does and no d(eps)/dt source appears.
void FvmSolver::reset_porosity_history(const CellStore& cells) {
  if (history_unset_) return;  // the first advance() starts from plug flow through the bed as it is
  for (auto& F : faces_)
    for (std::size_t f = 0; f < F.u.size(); ++f) {
      const double eps = face_porosity(cells, F, f);
      F.u[f] *= F.eps_old[f] / eps;
      F.eps_old[f] = eps;
    }
  eps_old_ = cells.porosity;
}

void FvmSolver::update_viscosity(const CellStore& cells, double mu) {
  for (std::size_t P = 0; P < eps_mu_.size(); ++P) {
    const double mu_t = turbulence_ ? turbulence_->turbulent_viscosity()[P] : 0.0;
    const double mu_wall = turbulence_ ? turbulence_->wall_viscosity()[P] : mu;
    eps_mu_[P] = cells.porosity[P] * (mu + mu_t);
    eps_mu_wall_[P] = cells.porosity[P] * mu_wall;
  }
}

double FvmSolver::reference_flow(double U, double dt) const {
  double q = std::fabs(U) * inlet_area_;
  for (std::size_t P = 0; P < eps_now_.size(); ++P)
    q += std::fabs(eps_now_[P] - eps_old_[P]) * grid_.volume / dt;
  return std::max(q, 1e-6 * inlet_area_);  // no inflow: measure against 1 um/s
}

MomentumInput FvmSolver::momentum_input(const FluidContext& ctx, double dt, bool update_d) const {
  MomentumInput in;
  in.grid = &grid_;
  in.faces = &faces_;
  in.eps_mu = &eps_mu_;
  in.eps_mu_wall = &eps_mu_wall_;
  in.pressure = &pressure_;
  in.density = ctx.gas_density;
  in.dt = dt;
  in.relaxation = settings_.relax_velocity;
  in.convection = settings_.convection;
  in.update_d = update_d;
  return in;
}

void FvmSolver::predict_momentum(const FluidContext& ctx, double dt, bool update_d) {
  const MomentumInput in = momentum_input(ctx, dt, update_d);
  for (int d = 0; d < 3; ++d) {
    if (!grid_.solved(d)) continue;
    momentum_.assemble(d, in, faces_[d]);
    momentum_.sweep(d, faces_[d], settings_.momentum_sweeps);
  }
}

void FvmSolver::correct(const std::vector<double>& pc) {
  for (int d = 0; d < 3; ++d) {
    FaceField& F = faces_[d];
    for (std::size_t f = 0; f < F.u.size(); ++f) {
      if (F.fixed[f]) continue;
      const double up = F.up_cell[f] < 0 ? 0.0 : pc[static_cast<std::size_t>(F.up_cell[f])];  // outlet: p' = 0
      F.u[f] += F.d[f] * (pc[static_cast<std::size_t>(F.low_cell[f])] - up);
    }
  }
  for (std::size_t P = 0; P < pressure_.size(); ++P) pressure_[P] += settings_.relax_pressure * pc[P];
}

namespace {
// Adds the wall time since the last call (or construction) to a total, s;
// skip() starts the next lap without counting.
class Lap {
 public:
  void to(double& total) {
    const auto now = std::chrono::steady_clock::now();
    total += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  void skip() { last_ = std::chrono::steady_clock::now(); }
 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};
}  // namespace

int FvmSolver::iterate(const FluidContext& ctx, double U, double dt) {
  const double ref = reference_flow(U, dt);
  for (int it = 1; it <= settings_.max_iterations; ++it) {
    Lap lap;
    predict_momentum(ctx, dt, it == 1);
    lap.to(cost_.momentum);
    if (it == 1) pressure_correction_.factorize(faces_);
    lap.to(cost_.pressure_matrix);
    outer_residual_ = continuity_imbalance(grid_, faces_, eps_now_, eps_old_, dt, imbalance_) / ref;
    if (!std::isfinite(outer_residual_))
      throw RunError("fvm: the gas velocity became non-finite at t = " + figure(ctx.time) +
                     " s; reduce the coupling interval (fluid dt = " + figure(dt) + " s)");
    lap.skip();
    linear_iterations_ += pressure_correction_.solve(imbalance_, 0.01 * settings_.tolerance, correction_);
    lap.to(cost_.pressure_solve);
    correct(correction_);
    if (outer_residual_ < settings_.tolerance) return it;
  }
  std::ostringstream o;
  o << "fvm: continuity residual " << outer_residual_ << " still above tolerance "
    << settings_.tolerance << " after " << settings_.max_iterations << " iterations at t = " << ctx.time
    << " s; raise [fluid] iterations or reduce the coupling interval (fluid dt = " << dt << " s)";
  throw RunError(o.str());
}

void FvmSolver::advance(const FluidContext& ctx, CellStore& cells, double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw RunError("fvm: fluid time step must be > 0 s");
  Lap lap;
  check_cells(cells);
  if (history_unset_) start_from_plug_flow(ctx, cells);
  history_unset_ = false;
  superficial_velocity_ = inlet_.at(ctx.time + dt);
  eps_now_ = cells.porosity;
  for (auto& F : faces_) F.u_old = F.u;
  load_faces(cells, ctx.gas_density, ctx.gravity, faces_);
  set_inlet(grid_, superficial_velocity_, faces_[2]);
  update_viscosity(cells, ctx.gas_viscosity);
  momentum_.prepare_viscous(momentum_input(ctx, dt, true));
  linear_iterations_ = 0;
  iterations_ = iterate(ctx, superficial_velocity_, dt);
  mass_balance_error_ = continuity_imbalance(grid_, faces_, eps_now_, eps_old_, dt, imbalance_) /
                        reference_flow(superficial_velocity_, dt);
  inlet_pressure_ = write_cells(grid_, faces_, pressure_, ctx.gas_density, ctx.gravity.z, cells).inlet_pressure;
  if (!std::isfinite(mass_balance_error_) || !std::isfinite(inlet_pressure_))
    throw RunError("fvm: the gas pressure became non-finite at t = " + figure(ctx.time) +
                   " s; reduce the coupling interval (fluid dt = " + figure(dt) + " s)");
  if (turbulence_) turbulence_->advance(grid_, faces_, cells, ctx, eps_old_, dt, superficial_velocity_);
  outlet_flow_ = outlet_flow(grid_, faces_[2]);
  eps_old_ = eps_now_;
  for (auto& F : faces_) F.eps_old = F.eps;
  gas_density_ = ctx.gas_density;
  gravity_z_ = ctx.gravity.z;
  ++steps_;
  total_iterations_ += iterations_;
  worst_mass_balance_error_ = std::max(worst_mass_balance_error_, mass_balance_error_);
  lap.to(cost_.step);
}

void FvmSolver::monitors(const CellStore&, Figures& out) const {
  out.set("pressure_drop", frictional_pressure_drop(inlet_pressure_, gas_density_, gravity_z_, height_),
          "Pa");
  out.set("superficial_velocity", superficial_velocity_, "m/s");
  out.set("outlet_superficial_velocity", inlet_area_ > 0 ? outlet_flow_ / inlet_area_ : 0, "m/s");
  out.set("mass_balance_error", mass_balance_error_, "-");
  out.set("continuity_residual", outer_residual_, "-");
  out.set("solver_iterations", iterations_, "-");
  out.set("pressure_solver_iterations", linear_iterations_, "-");
  if (turbulence_) out.set("turbulent_viscosity_max", turbulence_->max_turbulent_viscosity(), "Pa s");
}

void FvmSolver::report(Figures& out) const {
  out.set("fluid_steps", static_cast<double>(steps_), "-");
  out.set("mean_outer_iterations", steps_ ? static_cast<double>(total_iterations_) / steps_ : 0.0, "-");
  out.set("worst_mass_balance_error", worst_mass_balance_error_, "-");
  out.set("pressure_solver_direct", pressure_correction_.direct() ? 1 : 0, "-");
}

// Everything the next step reads besides the kernel's cells: face velocities
// and old porosities, pressure, porosity history, monitors and counters.
void FvmSolver::save_state(std::ostream& out) const {
  for (const FaceField& F : faces_) {
    state::put(out, F.u);
    state::put(out, F.eps_old);
  }
  state::put(out, pressure_);
  state::put(out, eps_old_);
  state::put(out, history_unset_);
  for (double x : {superficial_velocity_, inlet_pressure_, outlet_flow_, mass_balance_error_, outer_residual_,
                   gas_density_, gravity_z_, worst_mass_balance_error_})
    state::put(out, x);
  for (long long n : {static_cast<long long>(iterations_), static_cast<long long>(linear_iterations_), steps_,
                      total_iterations_})
    state::put(out, n);
  if (turbulence_) turbulence_->save_state(out);
}

void FvmSolver::load_state(std::istream& in) {
  for (FaceField& F : faces_) {
    state::get(in, F.u);
    state::get(in, F.eps_old);
  }
  state::get(in, pressure_);
  state::get(in, eps_old_);
  state::get(in, history_unset_);
  for (double* x : {&superficial_velocity_, &inlet_pressure_, &outlet_flow_, &mass_balance_error_,
                    &outer_residual_, &gas_density_, &gravity_z_, &worst_mass_balance_error_})
    state::get(in, *x);
  long long it = 0, linear = 0;
  state::get(in, it);
  state::get(in, linear);
  iterations_ = static_cast<int>(it);
  linear_iterations_ = static_cast<int>(linear);
  state::get(in, steps_);
  state::get(in, total_iterations_);
  if (turbulence_) turbulence_->load_state(in);
}

}  // namespace ovoid::fluid
