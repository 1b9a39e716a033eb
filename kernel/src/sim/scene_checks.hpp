// Checks of a built scene before its first step: what would otherwise fail
// during the run (or never end) is refused as bad input (InputError, exit 2)
// naming the run file's sections and keys.
#pragma once
#include <cstdint>
#include <string>

namespace ovoid {

struct RawRunFile;
struct SimState;
struct SceneSettings;

// Every [particle.*] centre inside the box; no two [particle.*] (and no
// particle and a wall) overlapping by more than run.overlap_stop_ratio,
// judged by their inscribed spheres (exact for spheres, a sure overlap for
// ellipsoids).
void check_initial_particles(const RawRunFile& file, const SimState& state, const SceneSettings& scene);
// Particles the scene will hold: [particle.*] plus every insertion's count
// (saturating at the largest std::uint64_t).
std::uint64_t scene_particle_count(const SimState& state, const SceneSettings& scene);
// Refuses a scene whose particle arrays, or the cells the fluid solver asks
// for (cells: their number), would not fit in the memory this process may use.
void check_memory(const RawRunFile& file, const SimState& state, const SceneSettings& scene, double cells);
// Steps the run will take: steps, or end_time / dt rounded up (the smaller
// when both are given).
double planned_steps(const SimState& state, const SceneSettings& scene);
// Refuses a run of more than sections::kMaxSteps steps (dt far below end_time).
void check_step_count(const RawRunFile& file, const SimState& state, const SceneSettings& scene);

}  // namespace ovoid
