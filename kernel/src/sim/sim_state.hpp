// What a step changes: the stores, the neighbour list, the clock, the random
// state of the insertions and which of them are done. The Simulation owns
// one; its readers (guards, monitors, summary, writers, tests) see it const.
#pragma once
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "ovoid/cells.hpp"
#include "ovoid/particles.hpp"
#include "sim/box.hpp"
#include "sim/neighbour.hpp"

namespace ovoid {

struct SimState {
  ParticleStore particles;
  std::optional<CellStore> cells;  // only when the scene has gas
  NeighbourList neighbours;
  Box box;
  double dt = 0;                   // s
  std::uint64_t step = 0;
  double time = 0;                 // s
  std::mt19937_64 rng;             // the insertions' draws, seeded by [run] seed
  std::vector<std::uint8_t> inserted;  // per [insert.*] of the scene: done
  double floor_area() const { return (box.hi.x - box.lo.x) * (box.hi.y - box.lo.y); }  // m^2
};

}  // namespace ovoid
