#include "sim/scene_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "core/memory.hpp"
#include "core/text.hpp"
#include "ovoid/errors.hpp"
#include "runfile/runfile.hpp"
#include "sim/kernel_sections.hpp"
#include "sim/scene_settings.hpp"
#include "sim/sim_state.hpp"

namespace ovoid {

namespace {
std::string vec_text(Vec3 v) { return num(v.x, 6) + "," + num(v.y, 6) + "," + num(v.z, 6); }

double inscribed_radius(const ParticleType& t) { return std::min({t.a, t.b, t.c}); }

void check_inside(const RawRunFile& file, const SimState& state, const SceneSettings& scene,
                  const std::vector<std::string>& names) {
  const ParticleStore& p = state.particles;
  const double ratio = scene.overlap_stop_ratio;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Vec3 x = p.position[i];
    for (int k = 0; k < 3; ++k)
      if (!(x[k] >= state.box.lo[k] && x[k] <= state.box.hi[k]))
        throw InputError(file.where(names[i], "position") + " = " + vec_text(x) + ": outside the box " +
                         "([domain] lo = " + vec_text(state.box.lo) + ", hi = " + vec_text(state.box.hi) +
                         "); place the centre inside it");
    const double r = inscribed_radius(p.type_of(i));
    for (const Wall& w : state.box.walls) {
      const double gap = w.gap(x) - r;  // < 0: the sphere crosses the wall
      if (gap < -ratio * r)
        throw InputError(file.where(names[i], "position") + " = " + vec_text(x) + ": the particle reaches " +
                         num(-gap, 4) + " m through the wall " + w.name + " (more than run.overlap_stop_ratio = " +
                         num(ratio, 4) + " of its smallest semi-axis " + num(r, 4) + " m); move it inside");
    }
  }
}

// Sweep along x over the particles sorted by x; along a periodic x the
// particles near hi also appear shifted by -L, so pairs across it are seen.
void check_apart(const RawRunFile& file, const SimState& state, const SceneSettings& scene,
                 const std::vector<std::string>& names) {
  const ParticleStore& p = state.particles;
  const std::size_t n = names.size();
  double reach = 0;
  for (std::size_t i = 0; i < n; ++i) reach = std::max(reach, 2 * inscribed_radius(p.type_of(i)));
  struct Entry { double x; std::size_t i; };
  std::vector<Entry> list;
  list.reserve(n);
  const double L = state.box.hi.x - state.box.lo.x;
  for (std::size_t i = 0; i < n; ++i) {
    list.push_back({p.position[i].x, i});
    if (state.box.periodic[0] && p.position[i].x > state.box.hi.x - reach) list.push_back({p.position[i].x - L, i});
  }
  std::sort(list.begin(), list.end(), [](const Entry& a, const Entry& b) { return a.x < b.x; });
  for (std::size_t u = 0; u < list.size(); ++u)
    for (std::size_t v = u + 1; v < list.size() && list[v].x - list[u].x < reach; ++v) {
      const std::size_t i = std::min(list[u].i, list[v].i), j = std::max(list[u].i, list[v].i);
      if (i == j) continue;
      const Vec3 d = p.position[j] + state.box.image_shift(p.position[i], p.position[j]) - p.position[i];
      const double ri = inscribed_radius(p.type_of(i)), rj = inscribed_radius(p.type_of(j));
      const double overlap = ri + rj - norm(d);
      if (overlap > scene.overlap_stop_ratio * std::min(ri, rj))
        throw InputError(file.path + " [" + names[i] + "] and [" + names[j] + "]: the particles overlap by " +
                         num(overlap, 4) + " m (centres " + num(norm(d), 4) + " m apart; more than " +
                         "run.overlap_stop_ratio = " + num(scene.overlap_stop_ratio, 4) +
                         " of the smaller semi-axis); move them apart");
    }
}

// Heap bytes per particle (ParticleStore, neighbour list with contact
// history, contact phase): summary.json's memory_bytes_per_particle of the
// bench beds is about 460 (spheres, settled) and 900 (ellipsoids, pouring);
// rounded up. The fluid arrays add 64 bytes.
constexpr double kBytesPerParticle = 1000, kFluidBytesPerParticle = 64;
// The kernel's CellStore: 4 doubles and 3 vectors per cell (a solver adds its own).
constexpr double kBytesPerCell = 4 * sizeof(double) + 3 * sizeof(Vec3);

std::string memory_limit_text(double usable) {
  return "the " + bytes_text(usable) + " this process may use (the smallest of the machine's memory, its "
         "cgroup limit and ulimit -v)";
}
}  // namespace

void check_initial_particles(const RawRunFile& file, const SimState& state, const SceneSettings& scene) {
  const std::vector<std::string> names = file.sections_with_prefix("particle.");
  check_inside(file, state, scene, names);
  check_apart(file, state, scene, names);
}

std::uint64_t scene_particle_count(const SimState& state, const SceneSettings& scene) {
  std::uint64_t n = state.particles.size();
  for (const auto& ins : scene.insertions)
    n = ins.count > std::numeric_limits<std::uint64_t>::max() - n ? std::numeric_limits<std::uint64_t>::max()
                                                                  : n + ins.count;
  return n;
}

void check_memory(const RawRunFile& file, const SimState& state, const SceneSettings& scene, double cells) {
  const double usable = usable_memory_bytes();
  if (!(usable > 0)) return;  // nothing to compare with
  const double per_particle = kBytesPerParticle + (cells > 0 ? kFluidBytesPerParticle : 0);
  const double particles = static_cast<double>(scene_particle_count(state, scene));
  if (particles * per_particle > usable) {
    const Insertion* largest = nullptr;
    for (const auto& ins : scene.insertions)
      if (!largest || ins.count > largest->count) largest = &ins;
    const std::string where = largest ? file.where("insert." + largest->name, "count") + " = " +
                                            num(static_cast<double>(largest->count), 6)
                                      : file.path + " [particle.*]";
    throw InputError(where + ": the scene's " + num(particles, 4) + " particles need about " +
                     bytes_text(particles * per_particle) + " (about " + num(per_particle, 3) +
                     " bytes each), more than " + memory_limit_text(usable) + "; insert fewer particles");
  }
  if (cells * kBytesPerCell > usable)
    throw InputError(file.where("fluid") + ": the fluid solver asks for " + num(cells, 4) + " cells, whose "
                     "kernel arrays alone need " + bytes_text(cells * kBytesPerCell) + ", more than " +
                     memory_limit_text(usable) + "; use fewer cells");
}

double planned_steps(const SimState& state, const SceneSettings& scene) {
  // The run ends at the first step with time >= end_time - dt/2.
  const double by_time = scene.end_time > 0 ? std::max(1.0, std::ceil(scene.end_time / state.dt - 0.5)) : 0;
  const double by_count = static_cast<double>(scene.max_steps);
  if (by_time > 0 && by_count > 0) return std::min(by_time, by_count);
  return by_time > 0 ? by_time : by_count;
}

void check_step_count(const RawRunFile& file, const SimState& state, const SceneSettings& scene) {
  const double steps = planned_steps(state, scene);
  if (!(steps <= sections::kMaxSteps))
    throw InputError(file.where("run", "dt") + " = " + num(state.dt, 6) + " s with [run] end_time = " +
                     num(scene.end_time, 6) + " s makes " + num(steps, 4) + " steps, more than the " +
                     num(sections::kMaxSteps, 4) + " a run can count; use a larger dt (dt = auto), a shorter "
                     "end_time or [run] steps");
}

}  // namespace ovoid
