#include "scene_helpers.hpp"

#include <omp.h>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/single_particle.hpp"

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
  while (sim.state().time < t - 0.5 * sim.state().dt) sim.advance();
}

double terminal_speed(const Simulation& sim, DragLaw& law, double porosity) {
  const double g = norm(sim.scene().gravity);
  return ovoid::terminal_speed(law, sim.state().particles, sim.state().particles.type[0], sim.state().particles.orientation[0],
                               sim.scene().gravity * (1 / g), g, porosity, sim.scene().gas);
}

}  // namespace ovoid::testing
