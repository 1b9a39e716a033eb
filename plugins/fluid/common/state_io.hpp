// Binary state of a fluid solver for checkpoints (Plugin::save_state /
// load_state): written and read by the same build, so raw bytes suffice.
// Reading checks the stream and the sizes, so a torn or foreign blob is an
// error (ovoid::InputError: the checkpoint does not fit this run), never
// silently wrong fields.
#pragma once
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "ovoid/errors.hpp"

namespace ovoid::fluid::state {

template <class T>
void put(std::ostream& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>, "raw state only");
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}
template <class T>
void put(std::ostream& out, const std::vector<T>& values) {
  put(out, static_cast<std::uint64_t>(values.size()));
  if (!values.empty()) out.write(reinterpret_cast<const char*>(values.data()), sizeof(T) * values.size());
}

template <class T>
void get(std::istream& in, T& value) {
  static_assert(std::is_trivially_copyable_v<T>, "raw state only");
  in.read(reinterpret_cast<char*>(&value), sizeof value);
  if (!in) throw InputError("checkpoint: the fluid solver state is truncated");
}
// The vector must already have the size the saved one had (the grid).
template <class T>
void get(std::istream& in, std::vector<T>& values) {
  std::uint64_t n = 0;
  get(in, n);
  if (n != values.size())
    throw InputError("checkpoint: the fluid solver state holds " + std::to_string(n) + " values where the grid has " +
                             std::to_string(values.size()));
  if (n) in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(sizeof(T) * n));
  if (!in) throw InputError("checkpoint: the fluid solver state is truncated");
}

}  // namespace ovoid::fluid::state
