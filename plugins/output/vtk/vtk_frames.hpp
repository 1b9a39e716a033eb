// The text of one frame's VTK XML files: particles as PolyData (.vtp),
// the gas cells as ImageData (.vti).
#pragma once
#include <cstdint>
#include <string>

#include "ovoid/cells.hpp"
#include "ovoid/particles.hpp"
#include "vtk_data_array.hpp"

namespace ovoid::output {

// Owned particles [0, owned()) as points with one VTK_VERTEX cell each.
std::string particles_vtp(const ParticleStore& particles, std::uint64_t step, double time_s,
                          VtkEncoding encoding);
// The cell grid as ImageData with cell data.
std::string cells_vti(const CellStore& cells, std::uint64_t step, double time_s,
                      VtkEncoding encoding);

// R diag(a, b, c) R^T (row-major, 9 values): symmetric, eigenvectors the
// body axes, eigenvalues the semi-axes, which is what a tensor glyph scales by.
void shape_tensor(Quat q, double a, double b, double c, double out[9]);

}  // namespace ovoid::output
