// Closures shared by the drag laws. Conventions (seed Table 1):
//   u - v   interstitial gas velocity minus particle velocity (slip), m/s;
//   Re      = rho_f d_v eps |u - v| / mu_f;
//   F       = 1/8 C_D rho_f pi d_v^2 eps^2 |u - v| (u - v) eps^-chi  (Di Felice 1994)
//   K       = F / (u - v), kg/s.
// Laws work with C_D Re instead of C_D: it stays finite as Re -> 0 (the Stokes
// limit), so K never becomes 0 * inf at zero slip.
#pragma once
#include <cmath>

namespace ovoid::drag {

constexpr double pi = 3.14159265358979323846;

// Particle Reynolds number, -.
inline double reynolds(double rho_f, double d_v, double porosity, double slip_speed, double mu_f) {
  return rho_f * d_v * porosity * slip_speed / mu_f;
}

// Di Felice (1994) exponent chi(Re) = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2);
// it tends to 3.7 at both ends (Re -> 0 is taken analytically).
inline double di_felice_chi(double re) {
  if (!(re > 0)) return 3.7;
  const double x = 1.5 - std::log10(re);
  return 3.7 - 0.65 * std::exp(-0.5 * x * x);
}

// K (kg/s) from C_D Re: K = (pi/8) (C_D Re) mu_f d_v eps^(1 - chi), the force
// law above with C_D |u - v| = (C_D Re) mu_f / (rho_f d_v eps).
inline double k_from_cd_re(double cd_re, double mu_f, double d_v, double porosity, double chi) {
  return 0.125 * pi * cd_re * mu_f * d_v * std::pow(porosity, 1.0 - chi);
}

// Wen & Yu (1966) single-sphere law as C_D Re: 24 (1 + 0.15 Re^0.687) below
// Re = 1000, C_D = 0.44 above.
inline double wen_yu_cd_re(double re) {
  return re < 1000 ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44 * re;
}
// Wen-Yu's eps^-2.65 (the two-fluid form beta = 3/4 C_D eps (1-eps) rho |u-v| /
// d eps^-2.65) is, per particle, Di Felice's form with a constant chi = 3.65.
constexpr double wen_yu_chi = 3.65;

// Ergun (1952) as a per-particle K = V_p beta / (1 - eps) with the two-fluid
// beta = a mu (1-eps)^2 / (eps (phi d_v)^2) + b rho (1-eps) |u-v| / (phi d_v).
// With the pressure-gradient force -V_p grad p acting on the particles, a
// fixed bed then obeys Ergun's dP/L = a mu (1-eps)^2 U / (eps^3 (phi d)^2)
//   + b rho (1-eps) U^2 / (eps^3 phi d), U = eps |u - v| the superficial slip.
struct ErgunConstants {
  double a = 150;   // viscous, -
  double b = 1.75;  // inertial, -
};
inline double ergun_k(const ErgunConstants& c, double rho_f, double mu_f, double volume,
                      double d_v, double sphericity, double porosity, double slip_speed) {
  const double d = sphericity * d_v;  // surface-volume (Sauter) diameter
  return volume * (c.a * mu_f * (1 - porosity) / (porosity * d * d) + c.b * rho_f * slip_speed / d);
}

}  // namespace ovoid::drag
