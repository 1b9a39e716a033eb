#include "ovoid/cells.hpp"

namespace ovoid {

CellStore::CellStore(int nx_, int ny_, int nz_, Vec3 lo_, Vec3 hi_)
    : nx(nx_), ny(ny_), nz(nz_), lo(lo_), hi(hi_) {
  spacing = {(hi.x - lo.x) / nx, (hi.y - lo.y) / ny, (hi.z - lo.z) / nz};
  cell_volume = spacing.x * spacing.y * spacing.z;
  const std::size_t n = static_cast<std::size_t>(nx) * ny * nz;
  porosity.assign(n, 1.0);
  drag_beta.assign(n, 0.0);
  drag_solid_momentum.assign(n, Vec3{});
  solid_fraction_raw.assign(n, 0.0);
  gas_velocity.assign(n, Vec3{});
  pressure.assign(n, 0.0);
  pressure_gradient.assign(n, Vec3{});
}

Vec3 CellStore::centre(int i, int j, int k) const {
  return {lo.x + (i + 0.5) * spacing.x, lo.y + (j + 0.5) * spacing.y, lo.z + (k + 0.5) * spacing.z};
}

}  // namespace ovoid
