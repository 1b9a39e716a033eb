// Particles and contact history as bytes, for messages between ranks.
#pragma once
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "ovoid/particles.hpp"

namespace ovoid::pack {

template <class T>
void put(std::vector<char>& b, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>, "plain data only");
  const std::size_t at = b.size();
  b.resize(at + sizeof(T));
  std::memcpy(b.data() + at, &v, sizeof(T));
}

template <class T>
T get(const char*& at) {
  T v;
  std::memcpy(&v, at, sizeof(T));
  at += sizeof(T);
  return v;
}

// Every per-particle array of particle i that the store holds.
inline void put_particle(std::vector<char>& b, const ParticleStore& p, std::size_t i) {
  p.for_each_array([&](const auto& v) { put(b, v[i]); });
}

// Appends the particle that put_particle wrote (the caller sets owned()).
inline void append_particle(const char*& at, ParticleStore& p) {
  p.for_each_array([&](auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    v.push_back(get<T>(at));
  });
}

// What changes between list builds: the state the contact sweep reads.
inline void put_motion(std::vector<char>& b, const ParticleStore& p, std::size_t i) {
  put(b, p.position[i]); put(b, p.orientation[i]); put(b, p.velocity[i]); put(b, p.angular_velocity[i]);
}
constexpr std::size_t kMotionBytes = sizeof(Vec3) * 3 + sizeof(Quat);

inline void get_motion(const char*& at, ParticleStore& p, std::size_t i) {
  p.position[i] = get<Vec3>(at); p.orientation[i] = get<Quat>(at);
  p.velocity[i] = get<Vec3>(at); p.angular_velocity[i] = get<Vec3>(at);
}

}  // namespace ovoid::pack
