#include "fluid_common.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ovoid::fluid {

void declare_inlet(ParamSpecs& specs) {
  specs.push_back(text("superficial_velocity", "0",
                       "inlet superficial gas velocity U (m/s) at the bottom face: a constant, or "
                       "'t0:U0, t1:U1, ...' (s:m/s) interpolated linearly, constant outside"));
  specs.back().unit = "m/s";
}

void declare_porosity_floor(ParamSpecs& specs) {
  // 0.1: far below a packed bed (0.35-0.45), so only a transient overlap
  // or a cell much smaller than a particle reaches it.
  specs.push_back(real("porosity_floor", "0.1", "-",
                       "cell porosity is clamped up to this before the gas equations divide by it "
                       "(counted in summary.json porosity_clamps)")
                      .range(0.01, 0.9));
}

TimeSchedule parse_inlet(const ParamSet& params) {
  try {
    TimeSchedule s = TimeSchedule::parse(params.text("superficial_velocity"));
    // Beyond 1e4 m/s (the kernel's bound on particle speeds) drag forces
    // leave the doubles; 1e9 s is the kernel's bound on times.
    for (const auto& [t, u] : s.points())
      if (!std::isfinite(t) || !std::isfinite(u) || std::fabs(u) > 1e4 || std::fabs(t) > 1e9)
        throw std::invalid_argument("values must be finite, speeds within +-1e4 m/s and times within 1e9 s");
    return s;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("[" + params.section() + "] superficial_velocity: " + e.what() +
                                " (give m/s, or 't0:U0, t1:U1, ...' with increasing times in s)");
  }
}

void check_gas_properties(double density, double viscosity) {
  if (!std::isfinite(density) || density < 0)
    throw std::invalid_argument("[gas] density must be a finite number >= 0 kg/m^3, got " +
                                figure(density));
  if (!std::isfinite(viscosity) || viscosity < 0)
    throw std::invalid_argument("[gas] viscosity must be a finite number >= 0 Pa s, got " +
                                figure(viscosity));
}

void require_gas_properties(double density, double viscosity, const std::string& solver) {
  check_gas_properties(density, viscosity);
  if (density <= 0 || viscosity <= 0)
    throw std::invalid_argument("fluid solver '" + solver +
                                "' needs [gas] density > 0 (kg/m^3) and viscosity > 0 (Pa s); got " +
                                figure(density) + " and " + figure(viscosity));
}

std::string figure(double value) {
  std::ostringstream o;
  o.precision(4);
  o << value;
  return o.str();
}

bool porosity_unset(const std::vector<double>& porosity) {
  for (double e : porosity)
    if (e != 1.0) return false;
  return true;
}

int positive_count(double value, const std::string& what) {
  if (!std::isfinite(value) || value < 1 || value > 1e6 || std::floor(value) != value)
    throw std::invalid_argument(what + " must be a whole number from 1 to 1e6, got " + figure(value));
  return static_cast<int>(value);
}

double frictional_pressure_drop(double p_inlet, double gas_density, double gravity_z,
                                double height) {
  // p(z) carries the gas weight: dp/dz = rho_f g_z in empty gas. Adding
  // rho_f g_z H (g_z < 0 for gravity pointing down) removes it.
  return p_inlet + gas_density * gravity_z * height;
}

}  // namespace ovoid::fluid
