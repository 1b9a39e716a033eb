// Between the kernel's cell-centred fields and the MAC grid: face values of
// porosity, drag and sources; the continuity imbalance of each cell; and the
// cell-centre gas velocity, pressure gradient and inlet pressure that the
// kernel interpolates to the particles.
#pragma once
#include <array>
#include <vector>

#include "mac_grid.hpp"
#include "ovoid/cells.hpp"
#include "ovoid/vec3.hpp"

namespace ovoid::fluid {

// Face porosity (mean of the two cells sharing the face; the inner one at the
// outlet), drag beta_f = eps_f mean(beta/eps), source S_f = mean(S) + rho eps_f g.
// With the cell velocity u_P = (mean superficial flux of its faces) / eps_P,
// which the kernel hands to the particles, the drag the gas feels on its face
// control volumes then sums to exactly the drag the particles feel in the
// cells (sum of (beta_P u_P - S_P) dV): no momentum is lost between phases.
void load_faces(const CellStore& cells, double density, Vec3 gravity,
                std::array<FaceField, 3>& faces);
// The face porosity load_faces() gives face f of F.
double face_porosity(const CellStore& cells, const FaceField& F, std::size_t f);
// Inlet faces carry the interstitial velocity U / eps_face (superficial U).
void set_inlet(const MacGrid& g, double superficial_velocity, FaceField& w);
// Net volumetric outflow plus (eps^{n+1} - eps^n) V / dt per cell (m^3/s);
// returns the sum of magnitudes.
double continuity_imbalance(const MacGrid& g, const std::array<FaceField, 3>& faces,
                            const std::vector<double>& eps_now, const std::vector<double>& eps_old,
                            double dt, std::vector<double>& imbalance);
// Outflow through the top face, m^3/s.
double outlet_flow(const MacGrid& g, const FaceField& w);

struct CellOutput {
  double inlet_pressure = 0;  // mean over the inlet face, Pa
};
// Cell-centre interstitial velocity (mean superficial flux of the two faces
// over the cell porosity), pressure and its gradient (mean of the two face
// gradients; at a wall the inner face's; at the inlet the lower half-cell's
// own momentum balance, which also sets the inlet pressure).
CellOutput write_cells(const MacGrid& g, const std::array<FaceField, 3>& faces,
                       const std::vector<double>& pressure, double density, double gravity_z,
                       CellStore& cells);

}  // namespace ovoid::fluid
