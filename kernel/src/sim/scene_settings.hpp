// The scene as the run file built it: what the run is asked to do, fixed
// after Simulation::build (SceneBuilder fills it).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ovoid/drag.hpp"
#include "ovoid/vec3.hpp"

namespace ovoid {

// One [insert.NAME]: `count` particles of `type` placed at `time` (whether
// it is done is the state's, SimState::inserted).
struct Insertion {
  std::string name;
  std::uint32_t type = 0;
  std::uint64_t count = 0;
  Vec3 lo, hi, velocity;
  double velocity_spread = 0;  // m/s, uniform in [-s, s] per component
  bool random_orientation = true;
  double time = 0;             // s
};

struct SceneSettings {
  std::string name;
  std::string run_file;        // path of the run file it was built from, for messages
  std::string restart_from;    // [run] restart, resolved; "" when none
  std::uint64_t seed = 0;      // [run] seed
  Vec3 gravity;                // m/s^2
  GasProperties gas;
  double end_time = 0;         // s, 0: none
  std::uint64_t max_steps = 0; // 0: none
  double settle_speed = 0;     // m/s, 0: off
  double overlap_stop_ratio = 0.5;
  int coupling_interval = 1;   // steps per fluid step
  std::string dt_reason;       // how dt was chosen
  // Time averages of the monitors from average_from (s; < 0: off), sampled
  // every average_interval steps: what converges in a chaotic fluidized bed.
  double average_from = -1;
  std::uint64_t average_interval = 100;
  std::vector<std::pair<std::string, std::string>> plugin_names;  // kind -> name
  std::vector<std::string> left_out;  // phases / stores the scene does not need, and why
  std::vector<Insertion> insertions;
  std::vector<std::size_t> load_walls;  // [run] wall_loads: indices into the box's walls
  std::uint64_t scene_particles = 0;  // placed by [particle.*] sections

  // All the scene's particles: [particle.*] and every [insert.*] count.
  std::uint64_t planned_particles() const {
    std::uint64_t n = scene_particles;
    for (const auto& ins : insertions) n += ins.count;
    return n;
  }
  // The plugin of a kind ("contact", "drag", ...), "-" when none.
  std::string plugin_of(const std::string& kind) const {
    for (const auto& [k, n] : plugin_names)
      if (k == kind) return n;
    return "-";
  }
};

}  // namespace ovoid
