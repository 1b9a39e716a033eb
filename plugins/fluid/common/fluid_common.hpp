// Pieces shared by ovoid's fluid solvers: the inlet superficial-velocity
// schedule, gas-property checks and the pressure-drop monitor. Compiled into
// each fluid plugin (this folder is not a plugin of its own).
#pragma once
#include <string>
#include <vector>

#include "ovoid/params.hpp"
#include "ovoid/plugin.hpp"
#include "ovoid/schedule.hpp"

namespace ovoid::fluid {

// Declares `superficial_velocity`: a constant (m/s) or "t0:U0, t1:U1, ...".
void declare_inlet(ParamSpecs& specs);
// Parses it; throws std::invalid_argument naming the parameter and the fault.
TimeSchedule parse_inlet(const ParamSet& params);

// Declares `porosity_floor` (FluidSolver::porosity_floor): the lowest cell
// porosity the solver takes, with its default and accepted range.
void declare_porosity_floor(ParamSpecs& specs);

// Throws std::invalid_argument if a gas property is negative or not finite
// (zero is accepted here: the kernel may hand the [gas] values in later).
void check_gas_properties(double density, double viscosity);
// Throws std::invalid_argument unless density > 0 and viscosity > 0, naming
// the [gas] keys to set (called when the solver really needs them).
void require_gas_properties(double density, double viscosity, const std::string& solver);

// True if no porosity has been filled in yet (every cell exactly 1, as a new
// CellStore): the first step must then not read the bed's appearance as a
// porosity change d(eps)/dt.
bool porosity_unset(const std::vector<double>& porosity);

// A number for messages, with 4 significant digits (1.5e-07 s, not 0.000000).
std::string figure(double value);

// Reads an integer-valued parameter component, e.g. a cell count given as a
// vec3 "10,1,30": throws unless it is a whole number from 1 to 1e6.
int positive_count(double value, const std::string& what);

// The inlet-to-outlet pressure drop without the gas's own weight:
// p_inlet - p_outlet - rho_f |g_z| H, with p_outlet = 0 (Pa).
double frictional_pressure_drop(double p_inlet, double gas_density, double gravity_z,
                                double height);

}  // namespace ovoid::fluid
