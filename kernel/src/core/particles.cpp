#include "ovoid/particles.hpp"

#include <algorithm>
#include <cmath>

#include "ovoid/shape.hpp"
#include "core/binary_io.hpp"
#include "core/renumber.hpp"

namespace ovoid {

ParticleType ParticleType::make(std::string name, double a, double b, double c, double density) {
  ParticleType t;
  t.name = std::move(name);
  t.a = a; t.b = b; t.c = c;
  t.density = density;
  t.volume = shape::volume(a, b, c);
  t.mass = density * t.volume;
  t.inertia = shape::principal_inertia(t.mass, a, b, c);
  t.inverse_inertia = {1 / t.inertia.x, 1 / t.inertia.y, 1 / t.inertia.z};
  t.d_v = shape::volume_equivalent_diameter(a, b, c);
  t.sphericity = shape::sphericity(a, b, c);
  t.bounding_radius = shape::bounding_radius(a, b, c);
  const double lo = std::min({a, b, c}), hi = std::max({a, b, c});
  t.is_sphere = (hi - lo) <= 1e-12 * hi;
  return t;
}

std::size_t ParticleStore::add(std::uint32_t type_index, Vec3 pos, Quat q, Vec3 vel, Vec3 omega) {
  id.push_back(next_id_++);
  type.push_back(type_index);
  position.push_back(pos);
  velocity.push_back(vel);
  orientation.push_back(normalized(q));
  angular_velocity.push_back(omega);
  force.emplace_back();
  torque.emplace_back();
  contact_force.emplace_back();
  contacts.push_back(0);
  if (fluid_enabled_) {
    fluid_force.emplace_back();
    drag_coefficient.push_back(0);
    gas_velocity.emplace_back();
    porosity.push_back(1);
  }
  owned_ = position.size();
  return position.size() - 1;
}

void ParticleStore::enable_fluid() {
  if (fluid_enabled_) return;
  fluid_enabled_ = true;
  fluid_force.assign(size(), Vec3{});
  drag_coefficient.assign(size(), 0.0);
  gas_velocity.assign(size(), Vec3{});
  porosity.assign(size(), 1.0);
}

void ParticleStore::reserve(std::size_t n) {
  id.reserve(n); type.reserve(n); position.reserve(n); velocity.reserve(n);
  orientation.reserve(n); angular_velocity.reserve(n); force.reserve(n); torque.reserve(n);
  contact_force.reserve(n); contacts.reserve(n);
  if (fluid_enabled_) {
    fluid_force.reserve(n); drag_coefficient.reserve(n); gas_velocity.reserve(n); porosity.reserve(n);
  }
}

void ParticleStore::clear_forces() { clear_forces(0, size()); }

void ParticleStore::clear_forces(std::size_t begin, std::size_t end) {
  const auto from = static_cast<std::ptrdiff_t>(begin), to = static_cast<std::ptrdiff_t>(end);
  std::fill(force.begin() + from, force.begin() + to, Vec3{});
  std::fill(torque.begin() + from, torque.begin() + to, Vec3{});
  std::fill(contact_force.begin() + from, contact_force.begin() + to, Vec3{});
}


void ParticleStore::reorder(const std::vector<std::uint32_t>& order) {
  for_each_array([&](auto& v) { renumber(v, order); });
}

void ParticleStore::retain(const std::vector<std::uint32_t>& kept) {
  // kept ascends and the owned particles come first: those kept of them stay owned
  const auto owned_kept = static_cast<std::size_t>(
      std::lower_bound(kept.begin(), kept.end(), static_cast<std::uint32_t>(owned_)) - kept.begin());
  // renumber() leaves the arrays alone for an empty order
  if (kept.empty()) for_each_array([](auto& v) { v.clear(); });
  else reorder(kept);
  owned_ = owned_kept;
}

std::size_t ParticleStore::index_of(std::uint64_t particle_id) const {
  return static_cast<std::size_t>(std::find(id.begin(), id.end(), particle_id) - id.begin());
}

std::size_t ParticleStore::bytes() const {
  std::size_t n = 0;
  for_each_array([&](const auto& v) { n += v.capacity() * sizeof(v[0]); });
  return n;
}

}  // namespace ovoid

namespace ovoid {

void ParticleStore::save(std::ostream& out) const {
  io::put(out, static_cast<std::uint64_t>(owned_));
  io::put(out, next_id_);
  io::put(out, static_cast<std::uint8_t>(fluid_enabled_));
  io::put(out, id); io::put(out, type); io::put(out, position); io::put(out, velocity);
  io::put(out, orientation); io::put(out, angular_velocity); io::put(out, force); io::put(out, torque);
  io::put(out, contact_force); io::put(out, contacts); io::put(out, fluid_force);
  io::put(out, drag_coefficient); io::put(out, gas_velocity); io::put(out, porosity);
}

void ParticleStore::load(std::istream& in) {
  std::uint64_t owned = 0;
  std::uint8_t fluid = 0;
  io::get(in, owned);
  io::get(in, next_id_);
  io::get(in, fluid);
  if (static_cast<bool>(fluid) != fluid_enabled_)
    throw InputError("checkpoint: the scene " + std::string(fluid ? "has no gas but the checkpoint does"
                                                                  : "has gas but the checkpoint has none"));
  io::get(in, id); io::get(in, type); io::get(in, position); io::get(in, velocity);
  io::get(in, orientation); io::get(in, angular_velocity); io::get(in, force); io::get(in, torque);
  io::get(in, contact_force); io::get(in, contacts); io::get(in, fluid_force);
  io::get(in, drag_coefficient); io::get(in, gas_velocity); io::get(in, porosity);
  owned_ = owned;
  for (auto t : type)
    if (t >= types.size()) throw InputError("checkpoint: a particle has a type this scene does not define");
}

}  // namespace ovoid
