// Raw binary reading and writing of plain values and vectors, for
// checkpoints (same build, same machine: no endianness conversion).
#pragma once
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "ovoid/errors.hpp"

namespace ovoid::io {

template <class T>
void put(std::ostream& o, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void get(std::istream& in, T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) throw InputError("checkpoint ends early: the file is truncated or not a checkpoint");
}
template <class T>
void put(std::ostream& o, const std::vector<T>& v) {
  put(o, static_cast<std::uint64_t>(v.size()));
  if (!v.empty()) o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
void get(std::istream& in, std::vector<T>& v) {
  std::uint64_t n = 0;
  get(in, n);
  if (n > (std::uint64_t{1} << 36)) throw InputError("checkpoint holds an implausible array size: not a checkpoint");
  v.resize(n);
  if (n) in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!in) throw InputError("checkpoint ends early: the file is truncated or not a checkpoint");
}
inline void put(std::ostream& o, const std::string& s) {
  put(o, static_cast<std::uint64_t>(s.size()));
  o.write(s.data(), static_cast<std::streamsize>(s.size()));
}
inline void get(std::istream& in, std::string& s) {
  std::uint64_t n = 0;
  get(in, n);
  if (n > (1u << 20)) throw InputError("checkpoint holds an implausible text: not a checkpoint");
  s.resize(n);
  in.read(s.data(), static_cast<std::streamsize>(n));
  if (!in) throw InputError("checkpoint ends early: the file is truncated or not a checkpoint");
}

}  // namespace ovoid::io
