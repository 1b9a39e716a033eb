#include "mac_grid.hpp"

namespace ovoid::fluid {

MacGrid::MacGrid(const CellStore& cells) {
  n = {cells.nx, cells.ny, cells.nz};
  h = {cells.spacing.x, cells.spacing.y, cells.spacing.z};
  area = {h[1] * h[2], h[0] * h[2], h[0] * h[1]};
  volume = h[0] * h[1] * h[2];
  slot = cells.ny == 1;
}

void FaceField::connect(const MacGrid& g, int dir) {
  const std::size_t count = g.faces(dir);
  for (auto* v : {&u, &u_old, &eps, &eps_old, &beta, &source, &aP, &b, &d}) v->assign(count, 0.0);
  a.assign(count, {});
  fixed.assign(count, 0);
  low_cell.assign(count, -1);
  up_cell.assign(count, -1);
  for (std::size_t f = 0; f < count; ++f) {
    auto ijk = g.face_ijk(dir, f);
    fixed[f] = g.fixed(dir, ijk) ? 1 : 0;
    if (g.inside(ijk)) up_cell[f] = static_cast<std::ptrdiff_t>(g.cell(ijk));
    ijk[dir] -= 1;
    if (g.inside(ijk)) low_cell[f] = static_cast<std::ptrdiff_t>(g.cell(ijk));
  }
}

}  // namespace ovoid::fluid
