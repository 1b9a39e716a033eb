// Binary state of a fluid solver for checkpoints (Plugin::save_state /
// load_state): the kernel's state I/O (ovoid/state_io.hpp), whose reads
// check the stream and the sizes, so a torn or foreign blob is an error
// (ovoid::InputError: the checkpoint does not fit this run), never silently
// wrong fields. A field's vector must already have the grid's size.
#pragma once
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "ovoid/state_io.hpp"

namespace ovoid::fluid::state {

using ovoid::state::put;

template <class T>
void get(std::istream& in, T& value) {
  ovoid::state::get(in, value);
}

// The vector must already have the size the saved one had (the grid).
template <class T>
void get(std::istream& in, std::vector<T>& values) {
  const std::uint64_t n = ovoid::state::get_size(in, sizeof(T));
  if (n != values.size())
    throw InputError("checkpoint: the fluid solver state holds " + std::to_string(n) + " values where the grid has " +
                     std::to_string(values.size()));
  if (n) in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(sizeof(T) * n));
  if (!in) ovoid::state::ends_early();
}

}  // namespace ovoid::fluid::state
