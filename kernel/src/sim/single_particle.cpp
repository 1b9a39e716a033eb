#include "sim/single_particle.hpp"

namespace ovoid {

double terminal_speed(DragLaw& law, const ParticleStore& store, std::uint32_t type, Quat q, Vec3 down,
                      double gravity, double porosity, const GasProperties& gas) {
  const ParticleType& t = store.types[type];
  const double weight = (t.mass - gas.density * t.volume) * gravity;
  if (!(weight > 0)) return 0;
  auto drag_force = [&](double v) {  // gas at rest, particle falling at v: u - v = -v down
    return single_particle_drag(law, DragContext{&store, gas}, type, q, -v * down, porosity) * v;
  };
  double lo = 0, hi = 1e-3;
  while (drag_force(hi) < weight && hi < 1e6) hi *= 2;
  if (!(drag_force(hi) >= weight)) return hi;
  for (int k = 0; k < 200 && hi - lo > 1e-12 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (drag_force(mid) < weight ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace ovoid
