#include "scene_helpers.hpp"

#include <omp.h>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"

namespace ovoid::testing {

std::unique_ptr<Simulation> build_scene(const std::string& text) {
  static PluginRegistry* registry = new PluginRegistry({plugin_dir()});
  omp_set_num_threads(1);  // as `ovoid run` by default; tiny scenes only pay for threads
  const std::string file = write_file(temp_dir("scene") + "/scene.ini", text);
  auto sim = Simulation::build(read_run_file(file, {}), *registry, RunOptions{});
  sim->initial_forces();
  return sim;
}

void run_until(Simulation& sim, double t) {
  while (sim.time < t - 0.5 * sim.dt) sim.advance();
}

double terminal_speed(const Simulation& sim, DragLaw& law, double porosity) {
  const ParticleStore& p = sim.particles;
  const ParticleType& t = p.types[p.type[0]];
  const double weight = (t.mass - sim.gas.density * t.volume) * norm(sim.gravity);
  auto drag_force = [&](double v) {
    const Vec3 slip{0, 0, v};  // gas at rest, particle falling: u - v points up
    double K = 0;
    DragBatch b;
    b.count = 1;
    b.type = &p.type[0];
    b.orientation = &p.orientation[0];
    b.slip_velocity = &slip;
    b.porosity = &porosity;
    b.drag_coefficient = &K;
    law.compute(DragContext{&p, sim.gas}, b);
    return K * v;
  };
  double lo = 0, hi = 1;
  while (drag_force(hi) < weight) hi *= 2;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (drag_force(mid) < weight ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace ovoid::testing
