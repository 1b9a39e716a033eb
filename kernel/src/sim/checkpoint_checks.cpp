#include "sim/checkpoint_checks.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "core/binary_io.hpp"
#include "sim/scene_settings.hpp"
#include "sim/sim_state.hpp"

namespace ovoid::checkpoint {

std::uint64_t checksum(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void put_sealed(std::ostream& out, const std::string& body) {
  io::put(out, static_cast<std::uint64_t>(body.size()));
  io::put(out, checksum(body));
  out.write(body.data(), static_cast<std::streamsize>(body.size()));
}

std::string get_sealed(std::istream& in) {
  std::uint64_t size = 0, sum = 0;
  io::get(in, size);
  io::get(in, sum);
  const std::uint64_t left = io::bytes_left(in);
  if (left < size)
    throw DamagedCheckpoint("checkpoint is truncated: it holds " + std::to_string(left) + " of the " +
                            std::to_string(size) + " bytes its header gives");
  if (left > size)
    throw DamagedCheckpoint("checkpoint has " + std::to_string(left - size) +
                            " bytes after its end: the file is damaged");
  std::string body(size, '\0');
  in.read(body.data(), static_cast<std::streamsize>(size));
  if (!in) io::ends_early();
  if (checksum(body) != sum) throw DamagedCheckpoint("checkpoint is damaged: its checksum does not match its contents");
  return body;
}

namespace {
struct Scene {
  Vec3 gravity, lo, hi;
  std::uint8_t periodic[3] = {0, 0, 0};
  std::uint64_t walls = 0, particles = 0, seed = 0;
};

Scene scene_of(const SimState& state, const SceneSettings& scene) {
  Scene s;
  s.gravity = scene.gravity;
  s.lo = state.box.lo;
  s.hi = state.box.hi;
  for (int k = 0; k < 3; ++k) s.periodic[k] = state.box.periodic[static_cast<std::size_t>(k)];
  s.walls = state.box.walls.size();
  s.particles = scene.planned_particles();
  s.seed = scene.seed;
  return s;
}

// Shortest text that reads back as the same double: values that differ in
// the last bit still print differently, and 0.03 prints as 0.03.
std::string text(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string text(Vec3 v) { return text(v.x) + "," + text(v.y) + "," + text(v.z); }

bool same(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

std::string axes(const std::uint8_t (&p)[3]) {
  std::string a;
  for (int k = 0; k < 3; ++k)
    if (p[k]) a += (a.empty() ? "" : ",") + std::string(1, "xyz"[k]);
  return a.empty() ? "none" : a;
}
}  // namespace

void put_scene(std::ostream& out, const SimState& state, const SceneSettings& scene) {
  const Scene s = scene_of(state, scene);
  io::put(out, s.gravity); io::put(out, s.lo); io::put(out, s.hi);
  for (auto p : s.periodic) io::put(out, p);
  io::put(out, s.walls); io::put(out, s.particles); io::put(out, s.seed);
}

void check_scene(std::istream& in, const SimState& state, const SceneSettings& scene) {
  Scene c;
  io::get(in, c.gravity); io::get(in, c.lo); io::get(in, c.hi);
  for (auto& p : c.periodic) io::get(in, p);
  io::get(in, c.walls); io::get(in, c.particles); io::get(in, c.seed);
  const Scene r = scene_of(state, scene);
  std::vector<std::string> diffs;
  auto differ = [&](const std::string& what, const std::string& saved, const std::string& now) {
    diffs.push_back(what + " " + saved + " in the checkpoint, " + now + " in the run file");
  };
  if (!same(c.gravity, r.gravity)) differ("[run] gravity", text(c.gravity), text(r.gravity));
  if (!same(c.lo, r.lo)) differ("[domain] lo", text(c.lo), text(r.lo));
  if (!same(c.hi, r.hi)) differ("[domain] hi", text(c.hi), text(r.hi));
  if (axes(c.periodic) != axes(r.periodic)) differ("[domain] periodic", axes(c.periodic), axes(r.periodic));
  if (c.walls != r.walls) differ("the number of walls", std::to_string(c.walls), std::to_string(r.walls));
  if (c.particles != r.particles)
    differ("the particle count ([particle.*] and [insert.*] count)", std::to_string(c.particles),
           std::to_string(r.particles));
  if (c.seed != r.seed) differ("[run] seed", std::to_string(c.seed), std::to_string(r.seed));
  if (diffs.empty()) return;
  std::string msg = "the run file contradicts the checkpoint: ";
  for (std::size_t k = 0; k < diffs.size(); ++k) msg += (k ? "; " : "") + diffs[k];
  throw InputError(msg + "; restart with the run file that wrote it");
}

namespace {
bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(Quat q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }
}  // namespace

void check_particles(const SimState& state) {
  const ParticleStore& p = state.particles;
  const std::size_t n = p.size();
  if (p.id.size() != n || p.type.size() != n || p.velocity.size() != n || p.orientation.size() != n ||
      p.angular_velocity.size() != n || p.force.size() != n || p.torque.size() != n || p.owned() > n)
    throw DamagedCheckpoint("checkpoint particle arrays differ in length: the file is damaged");
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.types[p.type[i]].bounding_radius;
    const Vec3 x = p.position[i];
    std::string bad;
    if (!finite(x)) bad = "position " + text(x) + " m is not finite";
    else if (!finite(p.velocity[i])) bad = "velocity " + text(p.velocity[i]) + " m/s is not finite";
    else if (!finite(p.angular_velocity[i])) bad = "angular velocity " + text(p.angular_velocity[i]) + " rad/s is not finite";
    else if (!finite(p.orientation[i])) bad = "orientation is not finite";
    else
      for (int k = 0; k < 3 && bad.empty(); ++k)
        // a particle pressed into a wall lies a little past the face; one
        // bounding diameter past it is no state a run reaches. Beyond an
        // open face a particle is on its way out (removed at the next check).
        if ((x[k] < state.box.lo[k] - 2 * r && !state.box.is_open(k, false)) ||
            (x[k] > state.box.hi[k] + 2 * r && !state.box.is_open(k, true)))
          bad = "position " + text(x) + " m is outside the domain " + text(state.box.lo) + " .. " + text(state.box.hi);
    if (!bad.empty())
      throw InputError("checkpoint particle " + std::to_string(p.id[i]) + ": " + bad +
                       "; the checkpoint is damaged or was edited, restart from another one");
  }
}

}  // namespace ovoid::checkpoint
