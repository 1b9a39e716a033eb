// The particle store: structure of arrays over particles, shape and mass once
// per particle type. Plugins receive it whole and loop themselves. Contact
// materials belong to the contact model (ContactModel::set_materials).
#pragma once
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "ovoid/vec3.hpp"

namespace ovoid {

// Shape, mass and inertia of one particle type. Derived fields are filled by
// ParticleType::make so they are always consistent with the semi-axes.
struct ParticleType {
  std::string name;
  double a = 0, b = 0, c = 0;    // semi-axes along body x', y', z', m
  double density = 0;            // kg/m^3
  // derived
  double volume = 0;             // m^3
  double mass = 0;               // kg
  Vec3 inertia;                  // principal moments about x', y', z', kg m^2
  Vec3 inverse_inertia;          // 1 / inertia, 1/(kg m^2): the integrator multiplies
  double d_v = 0;                // volume-equivalent diameter, m
  double sphericity = 1;         // -
  double bounding_radius = 0;    // largest semi-axis, m
  bool is_sphere = true;         // a == b == c (to round-off): sphere fast paths

  static ParticleType make(std::string name, double a, double b, double c, double density);
};

// Structure of arrays. Owned particles come first [0, owned), ghost copies
// (for a later domain decomposition) after them [owned, size()).
// Index i is the local index, which the kernel may renumber (reorder: it
// keeps particles that are near in space near in memory); id[i] is the
// global, stable identity.
class ParticleStore {
 public:
  std::vector<ParticleType> types;

  std::vector<std::uint64_t> id;
  std::vector<std::uint32_t> type;
  std::vector<Vec3> position;          // centre, m
  std::vector<Vec3> velocity;          // m/s
  std::vector<Quat> orientation;       // body -> world
  std::vector<Vec3> angular_velocity;  // world frame, rad/s
  std::vector<Vec3> force;             // total non-gravity force of this step, N
  std::vector<Vec3> torque;            // world frame, N m
  std::vector<Vec3> contact_force;     // contact part of force (for output), N
  // Pair and wall contacts of this particle at the last step, as writers see
  // it: the kernel counts them for frames and monitors, not every step.
  std::vector<std::uint32_t> contacts;
  // Gas coupling: allocated only when the scene has a fluid (has_fluid()).
  std::vector<Vec3> fluid_force;        // drag + pressure gradient, N
  std::vector<double> drag_coefficient; // K in F_drag = K (u - v), kg/s
  std::vector<Vec3> gas_velocity;       // u interpolated to the particle, m/s
  std::vector<double> porosity;         // epsilon_f at the particle, -

  std::size_t size() const { return position.size(); }
  std::size_t owned() const { return owned_; }
  bool has_fluid() const { return fluid_enabled_; }

  // Adds one owned particle with zero velocity and identity orientation unless
  // given; returns its local index.
  std::size_t add(std::uint32_t type_index, Vec3 pos, Quat q = {}, Vec3 vel = {},
                  Vec3 omega = {});
  void enable_fluid();  // allocates the coupling arrays
  void reserve(std::size_t n);
  void clear_forces();  // force, torque, contact_force := 0
  void clear_forces(std::size_t begin, std::size_t end);  // the same for particles [begin, end)

  // Renumbers the particles: local index k then holds the particle that was
  // at order[k] (a permutation of [0, size())); ids stay with the particles.
  void reorder(const std::vector<std::uint32_t>& order);
  // Keeps the particles at the local indices `kept` (ascending), in that
  // order, and drops the others (particles that left the domain).
  void retain(const std::vector<std::uint32_t>& kept);
  // Particles ever added: ids run from 0 to added() - 1, so added() - size()
  // is the number removed.
  std::uint64_t added() const { return next_id_; }

  // f(array) for every per-particle array the store holds (the fluid ones
  // only in a scene with gas): the one list that renumbering, dropping,
  // ghost copies and migration between ranks share.
  template <class F>
  void for_each_array(F&& f) {
    f(id); f(type); f(position); f(velocity); f(orientation); f(angular_velocity);
    f(force); f(torque); f(contact_force); f(contacts);
    if (!fluid_enabled_) return;
    f(fluid_force); f(drag_coefficient); f(gas_velocity); f(porosity);
  }
  template <class F>
  void for_each_array(F&& f) const {
    const_cast<ParticleStore&>(*this).for_each_array([&](const auto& v) { f(v); });
  }
  // The first n particles are owned, the rest ghost copies of particles
  // that other ranks own (parallel/ranks).
  void set_owned(std::size_t n) { owned_ = n; }

  const ParticleType& type_of(std::size_t i) const { return types[type[i]]; }
  // Local index of the particle with this id; size() if there is none.
  std::size_t index_of(std::uint64_t particle_id) const;
  std::size_t bytes() const;  // heap bytes held by the per-particle arrays
  // Binary state of every per-particle array (checkpoints; same build only).
  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  std::size_t owned_ = 0;
  std::uint64_t next_id_ = 0;
  bool fluid_enabled_ = false;
};

}  // namespace ovoid
