#include "mac_grid.hpp"

namespace ovoid::fluid {

MacGrid::MacGrid(const CellStore& cells) {
  n = {cells.nx, cells.ny, cells.nz};
  h = {cells.spacing.x, cells.spacing.y, cells.spacing.z};
  area = {h[1] * h[2], h[0] * h[2], h[0] * h[1]};
  volume = h[0] * h[1] * h[2];
  slot = cells.ny == 1;
}

void FaceField::resize(std::size_t count) {
  for (auto* v : {&u, &u_old, &eps, &eps_old, &beta, &source, &aP, &b, &d}) v->assign(count, 0.0);
  a.assign(count, {});
  fixed.assign(count, 0);
}

}  // namespace ovoid::fluid
