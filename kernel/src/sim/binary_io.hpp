// Raw binary reading and writing of plain values and vectors, for
// checkpoints (same build, same machine: no endianness conversion). Reading
// checks every size against what is left of the stream before allocating,
// so a damaged or foreign file fails with a message, never a huge allocation.
#pragma once
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "ovoid/errors.hpp"

namespace ovoid {

// A checkpoint that cannot be read whole (truncated, a checksum that does not
// match, a size past its end): `--restart DIR` falls back to an older one.
struct DamagedCheckpoint : InputError {
  using InputError::InputError;
};

namespace io {

[[noreturn]] inline void ends_early() {
  throw DamagedCheckpoint("checkpoint ends early: the file is truncated or not a checkpoint");
}

// Bytes left in the stream from here (a seekable stream: a file or a string).
inline std::uint64_t bytes_left(std::istream& in) {
  const auto here = in.tellg();
  in.seekg(0, std::ios::end);
  const auto end = in.tellg();
  in.seekg(here);
  if (here < 0 || end < here) return 0;
  return static_cast<std::uint64_t>(end - here);
}

template <class T>
void put(std::ostream& o, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void get(std::istream& in, T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) ends_early();
}
// A count of items of item_bytes each, checked against the bytes left.
inline std::uint64_t get_size(std::istream& in, std::size_t item_bytes) {
  std::uint64_t n = 0;
  get(in, n);
  if (item_bytes > 0 && n > bytes_left(in) / item_bytes)
    throw DamagedCheckpoint("checkpoint holds an array of " + std::to_string(n) + " items of " +
                            std::to_string(item_bytes) + " bytes, more than the " + std::to_string(bytes_left(in)) +
                            " bytes left in the file: it is damaged or not a checkpoint");
  return n;
}
template <class T>
void put(std::ostream& o, const std::vector<T>& v) {
  put(o, static_cast<std::uint64_t>(v.size()));
  if (!v.empty()) o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
void get(std::istream& in, std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::uint64_t n = get_size(in, sizeof(T));
  v.resize(n);
  if (n) in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!in) ends_early();
}
inline void put(std::ostream& o, const std::string& s) {
  put(o, static_cast<std::uint64_t>(s.size()));
  o.write(s.data(), static_cast<std::streamsize>(s.size()));
}
inline void get(std::istream& in, std::string& s) {
  const std::uint64_t n = get_size(in, 1);
  if (n > (1u << 20)) throw DamagedCheckpoint("checkpoint holds an implausible text: not a checkpoint");
  s.resize(n);
  in.read(s.data(), static_cast<std::streamsize>(n));
  if (!in) ends_early();
}

}  // namespace io
}  // namespace ovoid
