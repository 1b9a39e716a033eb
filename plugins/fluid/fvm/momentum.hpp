// Face momentum equations of the volume-averaged gas on the MAC grid:
//   d(rho eps u)/dt + div(rho eps u u) = -eps grad p - beta u + S + div(eps tau) + rho eps g,
//   tau = mu_e (grad u + grad u^T),
// implicit Euler in time, upwind or hybrid convection, implicit drag on the
// diagonal, no-slip walls, zero-gradient outlet. div(eps mu_e grad u) is
// implicit; the transposed part div(eps mu_e grad u^T) is a deferred source
// from the latest velocities. The time term uses the
// non-conservative form (continuity subtracted), which keeps a_P >= sum a_nb.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "mac_grid.hpp"

namespace ovoid::fluid {

enum class Convection { upwind, hybrid };

// What the momentum control volume of a face sees on one of its six sides.
struct MomentumLink {
  enum Kind : unsigned char { face, wall, inlet, open };  // open: no flux of momentum modelled
  Kind kind = open;
  std::size_t neighbour = 0;                 // face of the same direction (kind face)
  int flux_dir = 0;                          // direction of the faces carrying the flux
  std::array<std::ptrdiff_t, 2> flux_faces{-1, -1};  // averaged with weight 1/2 each
  std::array<std::ptrdiff_t, 4> cells{-1, -1, -1, -1};  // cells averaged for eps mu
  double area = 0;                           // of the control-volume side, m^2
  double area_over_distance = 0;             // m
  double sign = 1;                           // +1 upper side, -1 lower side (outward flux)
};

struct MomentumInput {
  const MacGrid* grid = nullptr;
  const std::array<FaceField, 3>* faces = nullptr;  // current velocities (for fluxes)
  const std::vector<double>* eps_mu = nullptr;       // eps * mu_e per cell, Pa s
  const std::vector<double>* eps_mu_wall = nullptr;  // eps * wall viscosity per cell, Pa s
  const std::vector<double>* pressure = nullptr;     // per cell, Pa (outlet: 0)
  double density = 0;                                // rho_f, kg/m^3
  double dt = 0;                                     // s
  double relaxation = 1;                             // alpha_u
  Convection convection = Convection::hybrid;
  bool update_d = true;                              // recompute the SIMPLEC d
};

class MomentumEquations {
 public:
  void build(const MacGrid& grid);
  // Per-step viscous coefficients of every side from eps mu_e (fixed over a
  // fluid step): call after the viscosity changed, before assemble().
  void prepare_viscous(const MomentumInput& in);
  // Coefficients of direction d (into F.a, F.aP, F.b, F.d): a_P already
  // divided by the relaxation factor, fixed neighbours moved into b.
  void assemble(int d, const MomentumInput& in, FaceField& F) const;
  // Symmetric Gauss-Seidel sweeps over the free faces of direction d.
  void sweep(int d, FaceField& F, int sweeps) const;
  // Volume fraction of the momentum control volume of face f (1/2 at the outlet).
  double cv_fraction(int d, std::size_t f) const { return fraction_[d][f]; }

 private:
  double side_flux(const MomentumLink& l, const std::array<FaceField, 3>& faces,
                   const MacGrid& g) const;
  double transposed_stress(int d, std::size_t f, const MomentumInput& in) const;
  void relax_free_face(std::size_t f, double area, const MomentumInput& in, FaceField& F) const;
  std::array<std::vector<std::array<MomentumLink, 6>>, 3> links_;
  std::array<std::vector<std::array<std::size_t, 6>>, 3> neighbours_;  // compact, for the sweeps
  std::array<std::vector<std::array<double, 6>>, 3> diffusion_;   // Gamma A / dist, kg/s
  std::array<std::vector<std::array<double, 6>>, 3> eps_mu_area_; // eps mu_e A, Pa s m^2
  std::array<std::vector<double>, 3> fraction_;
};

}  // namespace ovoid::fluid
