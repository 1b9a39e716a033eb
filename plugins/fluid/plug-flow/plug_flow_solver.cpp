#include "plug_flow_solver.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "../common/fluid_common.hpp"
#include "../common/state_io.hpp"
#include "ovoid/errors.hpp"

namespace ovoid::fluid {

void PlugFlow::declare(ParamSpecs& specs) {
  specs.push_back(integer("cells_z", "30", "number of gas layers along z (the flow direction)")
                      .range(1, 100000));
  declare_inlet(specs);
  declare_porosity_floor(specs);
}

PlugFlow::PlugFlow(const ParamSet& params, const PluginContext& ctx)
    : cells_z_(positive_count(static_cast<double>(params.integer("cells_z")),
                              "[" + params.section() + "] cells_z")),
      inlet_(parse_inlet(params)),
      porosity_floor_(params.real("porosity_floor")) {
  check_gas_properties(ctx.gas_density, ctx.gas_viscosity);
}

void PlugFlow::check_grid(const CellStore& cells) const {
  if (cells.nx != 1 || cells.ny != 1 || cells.nz != cells_z_ || cells.size() == 0)
    throw RunError("plug-flow needs a 1 x 1 x " + std::to_string(cells_z_) + " cell column, got " +
                   std::to_string(cells.nx) + " x " + std::to_string(cells.ny) + " x " +
                   std::to_string(cells.nz));
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (!(cells.porosity[k] > 0 && cells.porosity[k] <= 1) || !std::isfinite(cells.drag_beta[k]))
      throw RunError("plug-flow: layer " + std::to_string(k) + " has porosity " +
                     std::to_string(cells.porosity[k]) + " and drag " +
                     std::to_string(cells.drag_beta[k]) +
                     "; porosity must lie in (0, 1] (check the couple phase's porosity clamp)");
}

void PlugFlow::initialise(const FluidContext& ctx, CellStore& cells) {
  check_grid(cells);
  check_gas_properties(ctx.gas_density, ctx.gas_viscosity);
  const std::size_t nz = cells.size();
  porosity_old_ = cells.porosity;
  history_unset_ = porosity_unset(cells.porosity);
  face_flux_.assign(nz + 1, inlet_.at(ctx.time));
  layer_flux_old_.assign(nz, inlet_.at(ctx.time));
  superficial_velocity_ = inlet_.at(ctx.time);
  // A first pressure field so particles see buoyancy and drag from the start.
  integrate_pressure(ctx, cells, 0);
}

void PlugFlow::update_fluxes(const CellStore& cells, double U, double dt) {
  // Continuity per layer: dq = -(eps^{n+1} - eps^n) dz / dt (an expanding
  // bed draws gas in, a compacting one pushes it out).
  const double dz = cells.spacing.z;
  face_flux_[0] = U;
  double imbalance = 0, scale = std::fabs(U);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const double deps_dt = dt > 0 ? (cells.porosity[k] - porosity_old_[k]) / dt : 0;
    face_flux_[k + 1] = face_flux_[k] - deps_dt * dz;
    imbalance += std::fabs(face_flux_[k + 1] - face_flux_[k] + deps_dt * dz);
    scale += std::fabs(deps_dt) * dz;
  }
  mass_balance_error_ = scale > 0 ? imbalance / scale : 0;
}

void PlugFlow::integrate_pressure(const FluidContext& ctx, CellStore& cells, double dt) {
  const double rho = ctx.gas_density, gz = ctx.gravity.z, dz = cells.spacing.z;
  double p_top = 0;  // pressure at the upper face of layer k, Pa (outlet: 0)
  for (std::size_t k = cells.size(); k-- > 0;) {
    const double eps = cells.porosity[k];
    const double q = 0.5 * (face_flux_[k] + face_flux_[k + 1]);
    const double u = q / eps;
    const double dq_dt = dt > 0 ? (q - layer_flux_old_[k]) / dt : 0;
    const double dpdz =
        (-cells.drag_beta[k] * u + cells.drag_solid_momentum[k].z - rho * dq_dt) / eps + rho * gz;
    if (!std::isfinite(dpdz))
      throw RunError("plug-flow: pressure gradient in layer " + std::to_string(k) +
                     " is not finite (drag " + std::to_string(cells.drag_beta[k]) + ")");
    cells.gas_velocity[k] = {0, 0, u};
    cells.pressure_gradient[k] = {0, 0, dpdz};
    cells.pressure[k] = p_top - 0.5 * dz * dpdz;
    p_top -= dz * dpdz;
    layer_flux_old_[k] = q;
  }
  inlet_pressure_ = p_top;
  gas_density_ = rho;
  gravity_z_ = gz;
  height_ = cells.hi.z - cells.lo.z;
}

void PlugFlow::advance(const FluidContext& ctx, CellStore& cells, double dt) {
  if (!(dt > 0)) throw RunError("plug-flow: fluid time step must be > 0 s");
  check_grid(cells);
  // If the porosity was filled only after initialise(), the first step takes
  // the bed as it is, without a porosity change.
  if (history_unset_) porosity_old_ = cells.porosity;
  history_unset_ = false;
  superficial_velocity_ = inlet_.at(ctx.time + dt);
  update_fluxes(cells, superficial_velocity_, dt);
  integrate_pressure(ctx, cells, dt);
  porosity_old_ = cells.porosity;
}

void PlugFlow::monitors(const CellStore&, Figures& out) const {
  out.set("pressure_drop",
          frictional_pressure_drop(inlet_pressure_, gas_density_, gravity_z_, height_), "Pa");
  out.set("superficial_velocity", superficial_velocity_, "m/s");
  out.set("outlet_superficial_velocity", face_flux_.empty() ? 0 : face_flux_.back(), "m/s");
  out.set("mass_balance_error", mass_balance_error_, "-");
  out.set("solver_iterations", 0, "-");  // closed-form per step: no iterative solve
}

void PlugFlow::save_state(std::ostream& out) const {
  for (const auto* v : {&face_flux_, &layer_flux_old_, &porosity_old_}) state::put(out, *v);
  for (double x : {inlet_pressure_, superficial_velocity_, gas_density_, gravity_z_, height_, mass_balance_error_})
    state::put(out, x);
  state::put(out, history_unset_);
}

void PlugFlow::load_state(std::istream& in) {
  for (auto* v : {&face_flux_, &layer_flux_old_, &porosity_old_}) state::get(in, *v);
  for (double* x : {&inlet_pressure_, &superficial_velocity_, &gas_density_, &gravity_z_, &height_,
                    &mass_balance_error_})
    state::get(in, *x);
  state::get(in, history_unset_);
}

}  // namespace ovoid::fluid
