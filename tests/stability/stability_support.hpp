// Helpers of the stability tests: build a scene from run-file text and step
// it, the mechanical energy of the particles, and `ovoid run` on run-file
// text with its exit status, stderr and summary.json.
#pragma once
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/simulation.hpp"

namespace ovoid::stability {

// Ellipsoids and spheres poured between walls, periodic in x, the spheres
// 0.01 s (500 steps) later: contacts, walls, periodic pairs, an insertion
// and neighbour-list builds along the way (1500 steps).
extern const char* const kPouredMixedBed;
// 180 ellipsoids and 120 spheres poured between walls, periodic in x, and
// its checkpoint after 12000 steps on one thread (made once per test
// program): a settled bed with many contacts, walls and periodic pairs.
extern const char* const kSettledMixedBed;
const std::string& settled_mixed_bed_state();
// Two scenes restored from that checkpoint (one OpenMP thread set).
std::pair<std::unique_ptr<Simulation>, std::unique_ptr<Simulation>> settled_mixed_bed_pair();

// Same bits: NaN-safe and exact, unlike ==.
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
// The same step and particles, bit for bit (gtest expectations).
void expect_same_state(const Simulation& a, const Simulation& b);

// Both run-file passes and the first forces (one OpenMP thread).
std::unique_ptr<Simulation> build_scene(const std::string& run_file_text);

// Kinetic (translational + rotational), J.
double kinetic_energy(const Simulation& sim);
// Kinetic plus gravitational potential m |g| (z - floor), J.
double mechanical_energy(const Simulation& sim);

struct RunResult {
  int status = -1;          // exit status of `ovoid run`
  std::string err;          // its stderr
  nlohmann::json summary;   // summary.json (null when none was written)
};
// Writes the text to a temporary run file and runs `ovoid run FILE --quiet`.
RunResult run_text(const std::string& run_file_text, const std::vector<std::string>& sets = {});

// Message of a warning of summary.json containing `part`, or "".
std::string warning_with(const nlohmann::json& summary, const std::string& part);
std::string warning_with(const Simulation& sim, const std::string& part);

}  // namespace ovoid::stability
