// Test scenes for the contact models' unit tests: sphere types made by hand
// (closed-form mass and inertia, independent of the kernel's shape code), one
// contact with its geometry from the sphere positions, and a head-on impact
// integrated with velocity Verlet on the relative coordinate.
#pragma once
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ovoid/contact.hpp"
#include "ovoid/particles.hpp"

namespace ovoid::contact::testing {

constexpr double pi = 3.14159265358979323846;

// A particle type's material as a run file gives it ([type.NAME] keys); the
// seed's Table 2 by default: E = 1e7 Pa, nu = 0.3, mu_s = 0.3, e = 0.5.
struct Material {
  double youngs_modulus = 1e7;  // Pa
  double poisson_ratio = 0.3;   // -
  double friction = 0.3;        // -
  double rolling_friction = 0;  // m
  double restitution = 0.5;     // -
};

inline Material seed_material(double restitution = 0.5, double rolling_friction = 0) {
  Material m;
  m.rolling_friction = rolling_friction;
  m.restitution = restitution;
  return m;
}

inline std::string exact(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// Hands the model its materials as the kernel would: one per type of the
// store, in the keys the model declares, and the walls' keys (default: one
// wall, z-, that gives none, so it has the particle's material).
// Keys: the class whose declare_material names the keys (the model's own
// class, also for a model loaded from its plugin).
template <class Keys>
void give_materials_as(ContactModel& model, const std::vector<Material>& types,
                       const std::vector<std::map<std::string, std::string>>& walls = {{}}) {
  MaterialKeys keys;
  Keys::declare_material(keys);
  ParamSpecs type_specs, wall_specs;
  for (const auto& k : keys) {
    if (k.for_types) type_specs.push_back(k.spec);
    if (k.for_walls) {
      wall_specs.push_back(k.spec);
      wall_specs.back().default_value.clear();
    }
  }
  ContactMaterials given;
  for (std::size_t t = 0; t < types.size(); ++t) {
    const Material& m = types[t];
    const std::map<std::string, std::string> all = {
        {"youngs_modulus", exact(m.youngs_modulus)}, {"poisson_ratio", exact(m.poisson_ratio)},
        {"friction", exact(m.friction)}, {"rolling_friction", exact(m.rolling_friction)},
        {"restitution", exact(m.restitution)}};
    std::map<std::string, std::string> values;
    for (const auto& s : type_specs)
      if (all.count(s.name)) values[s.name] = all.at(s.name);
    given.types.emplace_back("type.t" + std::to_string(t), type_specs, values);
  }
  const char* faces[] = {"z-", "z+", "x-", "x+", "y-", "y+"};
  for (std::size_t w = 0; w < walls.size(); ++w)
    given.walls.push_back({faces[w % 6], ParamSet("wall." + std::string(faces[w % 6]), wall_specs, walls[w])});
  model.set_materials(given);
}

template <class Model>
void give_materials(Model& model, const std::vector<Material>& types,
                    const std::vector<std::map<std::string, std::string>>& walls = {{}}) {
  give_materials_as<Model>(model, types, walls);
}

// Ellipsoid type with semi-axes a, b, c (m): m = rho 4/3 pi abc,
// I_x' = m (b^2 + c^2) / 5 and cyclic.
inline ParticleType hand_made_type(const char* name, double a, double b, double c, double density) {
  ParticleType t;
  t.name = name;
  t.a = a; t.b = b; t.c = c;
  t.density = density;
  t.volume = 4.0 / 3.0 * pi * a * b * c;
  t.mass = density * t.volume;
  t.inertia = {t.mass * (b * b + c * c) / 5, t.mass * (a * a + c * c) / 5, t.mass * (a * a + b * b) / 5};
  t.inverse_inertia = {1 / t.inertia.x, 1 / t.inertia.y, 1 / t.inertia.z};
  t.d_v = 2 * std::cbrt(a * b * c);
  t.bounding_radius = std::fmax(a, std::fmax(b, c));
  t.is_sphere = (a == b && b == c);
  return t;
}

inline ParticleType sphere_type(const char* name, double radius, double density) {
  return hand_made_type(name, radius, radius, radius, density);
}

// One contact of a ContactBatch with its own storage. Particle i = 0, j = 1
// (or wall 0).
struct OneContact {
  std::uint32_t i = 0, j = 1;
  Vec3 normal;
  double overlap = 0;
  Vec3 point;
  double r_star = 0;
  double history[3] = {0, 0, 0};
  Vec3 force, torque_i, torque_j;

  ContactBatch batch(bool wall = false) {
    ContactBatch b;
    b.count = 1;
    b.is_wall = wall;
    b.i = &i;
    b.j = &j;
    b.normal = in(normal);
    b.overlap = &overlap;
    b.contact_point = in(point);
    b.r_star = &r_star;
    b.history = history;  // one contact: stride 1
    b.force_on_i = out(force);
    b.torque_on_i = out(torque_i);
    b.torque_on_j = out(torque_j);
    return b;
  }
  // A single contact's vector as the batch's three component arrays of length 1.
  static Vec3Arrays<const double> in(const Vec3& v) { return {&v.x, &v.y, &v.z}; }
  static Vec3Arrays<double> out(Vec3& v) { return {&v.x, &v.y, &v.z}; }
  // Sphere-sphere geometry from the store: n from i to j, delta = r_i + r_j - d,
  // C in the middle of the overlap, R* = r_i r_j / (r_i + r_j). False: apart.
  bool from_spheres(const ParticleStore& s) {
    const Vec3 d = s.position[j] - s.position[i];
    const double dist = norm(d), ri = s.type_of(i).a, rj = s.type_of(j).a;
    normal = d / dist;
    overlap = ri + rj - dist;
    point = s.position[i] + (ri - 0.5 * overlap) * normal;
    r_star = ri * rj / (ri + rj);
    return overlap > 0;
  }
  // Sphere i against the plane z = 0 below it (wall 0): n = -z, R* = r.
  bool from_floor(const ParticleStore& s) {
    j = 0;
    const double r = s.type_of(i).a;
    const Vec3 x = s.position[i];
    normal = {0, 0, -1};
    overlap = r - x.z;
    point = {x.x, x.y, 0.5 * (x.z - r)};
    r_star = r;
    return overlap > 0;
  }
};

// Result of a head-on impact at speed v (m/s).
struct Impact {
  double contact_time = 0;   // s
  double max_overlap = 0;    // m
  double max_force = 0;      // N
  double rebound_speed = 0;  // m/s
};

// Head-on impact: i rests at the origin (or is the sphere above the floor),
// j (or the sphere) carries the relative velocity; velocity Verlet on the
// relative coordinate with relative acceleration -F_on_i / m* (m* = m for a
// wall), calling the model each step. steps_per_contact sets dt from t_guess.
template <class Model>
Impact head_on_impact(Model& model, ParticleStore& s, double m_star, double speed, bool wall,
                      double t_guess, int steps_per_contact) {
  OneContact c;
  const std::uint32_t mover = wall ? 0 : 1;
  const double r = s.type_of(mover).a;
  s.velocity[mover] = wall ? Vec3{0, 0, -speed} : Vec3{-speed, 0, 0};
  s.position[mover] = wall ? Vec3{0, 0, r} : Vec3{s.type_of(0).a + r, 0, 0};  // just touching
  const double dt = t_guess / steps_per_contact;
  ContactContext ctx{&s, dt};
  auto force = [&]() -> Vec3 {
    const bool touching = wall ? c.from_floor(s) : c.from_spheres(s);
    if (!touching) return {};
    const ContactBatch b = c.batch(wall);
    model.compute(ctx, b);
    return c.force;
  };
  // Relative acceleration of the mover: F_on_mover / m* = -F_on_i / m* (pair);
  // for the wall the mover is i itself.
  auto accel = [&](Vec3 f) { return (wall ? 1.0 : -1.0) / m_star * f; };
  Impact out;
  Vec3 a = accel(force());
  double t = 0, last_overlap = 0;
  for (long n = 0; n < 20L * steps_per_contact; ++n) {
    s.velocity[mover] += 0.5 * dt * a;
    s.position[mover] += dt * s.velocity[mover];
    const Vec3 f = force();
    a = accel(f);
    s.velocity[mover] += 0.5 * dt * a;
    t += dt;
    const double overlap = c.overlap;
    if (overlap > 0) {
      out.max_overlap = std::fmax(out.max_overlap, overlap);
      out.max_force = std::fmax(out.max_force, norm(f));
    } else {  // separated: interpolate the moment the overlap crossed 0
      out.contact_time = t - dt * (-overlap) / (last_overlap - overlap);
      out.rebound_speed = norm(s.velocity[mover]);
      return out;
    }
    last_overlap = overlap;
  }
  return out;  // never separated: contact_time stays 0
}

}  // namespace ovoid::contact::testing
