// Saved states in checkpoints: plain values, texts and vectors in the
// machine's layout, read back by the same build on the same kind of machine.
// The kernel's own state, the fluid solvers' and the writers' (Plugin::
// save_state / load_state) all go through these. Reading checks every size
// against the bytes left in the stream before allocating, so a damaged or
// foreign state fails with a message (DamagedState), never a huge
// allocation or values read from past its end.
#pragma once
#include <cstdint>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "ovoid/errors.hpp"

namespace ovoid {

// A saved state that cannot be read whole: it ends early, or holds a size
// past its end. An InputError: the checkpoint does not fit.
struct DamagedState : InputError {
  using InputError::InputError;
};

namespace state {

[[noreturn]] inline void ends_early() {
  throw DamagedState("the saved state ends early: the checkpoint is truncated or not one of this build");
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
void put(std::ostream& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>, "raw state only");
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
void get(std::istream& in, T& v) {
  static_assert(std::is_trivially_copyable_v<T>, "raw state only");
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) ends_early();
}

// A count of items of item_bytes each, checked against the bytes left.
inline std::uint64_t get_size(std::istream& in, std::size_t item_bytes) {
  std::uint64_t n = 0;
  get(in, n);
  const std::uint64_t left = bytes_left(in);
  if (item_bytes > 0 && n > left / item_bytes)
    throw DamagedState("the saved state holds an array of " + std::to_string(n) + " items of " +
                       std::to_string(item_bytes) + " bytes, more than the " + std::to_string(left) +
                       " bytes left: the checkpoint is damaged or not one of this build");
  return n;
}

template <class T>
void put(std::ostream& out, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>, "raw state only");
  put(out, static_cast<std::uint64_t>(v.size()));
  if (!v.empty())
    out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T>
void get(std::istream& in, std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>, "raw state only");
  v.resize(get_size(in, sizeof(T)));
  if (!v.empty()) in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  if (!in) ends_early();
}

inline void put(std::ostream& out, const std::string& s) {
  put(out, static_cast<std::uint64_t>(s.size()));
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

inline void get(std::istream& in, std::string& s) {
  s.resize(get_size(in, 1));
  in.read(s.data(), static_cast<std::streamsize>(s.size()));
  if (!in) ends_early();
}

inline void put(std::ostream& out, const std::vector<std::string>& v) {
  put(out, static_cast<std::uint64_t>(v.size()));
  for (const auto& s : v) put(out, s);
}

inline void get(std::istream& in, std::vector<std::string>& v) {
  v.resize(get_size(in, sizeof(std::uint64_t)));
  for (auto& s : v) get(in, s);
}

template <class T>
void put(std::ostream& out, const std::optional<T>& v) {
  put(out, static_cast<std::uint8_t>(v.has_value()));
  if (v) put(out, *v);
}

template <class T>
void get(std::istream& in, std::optional<T>& v) {
  std::uint8_t has = 0;
  get(in, has);
  v.reset();
  if (!has) return;
  T value{};
  get(in, value);
  v = value;
}

// The layout number a plugin's state starts with, so a state of another
// layout is refused with a message instead of read as garbage.
inline void put_layout(std::ostream& out, std::uint32_t layout) { put(out, layout); }
inline void expect_layout(std::istream& in, std::uint32_t layout, const char* owner) {
  std::uint32_t saved = 0;
  get(in, saved);
  if (saved != layout)
    throw InputError(std::string("the ") + owner + "'s saved state has layout " + std::to_string(saved) +
                     ", this build reads " + std::to_string(layout));
}

}  // namespace state
}  // namespace ovoid
