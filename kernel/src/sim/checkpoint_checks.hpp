// What a checkpoint is checked for before a run continues from it: that the
// file is whole (its size and an FNV-1a checksum over its body, format 5 on),
// that it was written by a scene the run file still describes (gravity,
// domain, particle count, seed), and that the state read is one a run can go
// on from (consistent array sizes, finite values, particles in the domain).
#pragma once
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>

namespace ovoid {

struct SimState;
struct SceneSettings;

namespace checkpoint {

// FNV-1a, 64 bits: cheap, and any torn or flipped byte changes it.
std::uint64_t checksum(const std::string& bytes);

// Writes the body behind its size and checksum; reads them back and returns
// the body, throwing DamagedCheckpoint when the file is short or the sum
// differs (nothing is allocated beyond what the file holds).
void put_sealed(std::ostream& out, const std::string& body);
std::string get_sealed(std::istream& in);

// The scene a checkpoint belongs to; the run file's must match it.
void put_scene(std::ostream& out, const SimState& state, const SceneSettings& scene);
void check_scene(std::istream& in, const SimState& state, const SceneSettings& scene);

// The restored particles: InputError naming the particle and the value.
void check_particles(const SimState& state);

}  // namespace checkpoint
}  // namespace ovoid
