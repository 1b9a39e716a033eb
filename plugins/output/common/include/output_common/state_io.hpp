// A writer's own state in a checkpoint (Plugin::save_state / load_state):
// plain values, texts and vectors in the machine's layout, read back by the
// same build on the same kind of machine, as the rest of a checkpoint. Each
// writer starts its state with a layout number of its own, so a state of
// another layout is refused with a message instead of read as garbage.
#pragma once
#include <cstdint>
#include <istream>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ovoid::output::state {

template <class T>
void put(std::ostream& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
void get(std::istream& in, T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) throw std::runtime_error("the writer's saved state ends early");
}

// Sizes are checked against what is left in the stream, so a damaged state
// fails with a message rather than a huge allocation.
inline std::uint64_t get_size(std::istream& in, std::size_t item_bytes) {
  std::uint64_t n = 0;
  get(in, n);
  const auto here = in.tellg();
  in.seekg(0, std::ios::end);
  const auto end = in.tellg();
  in.seekg(here);
  if (here < 0 || end < here || n > static_cast<std::uint64_t>(end - here) / item_bytes)
    throw std::runtime_error("the writer's saved state is damaged (a size past its end)");
  return n;
}

template <class T>
void put(std::ostream& out, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  put(out, static_cast<std::uint64_t>(v.size()));
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T>
void get(std::istream& in, std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  v.resize(get_size(in, sizeof(T)));
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  if (!in) throw std::runtime_error("the writer's saved state ends early");
}

inline void put(std::ostream& out, const std::string& s) {
  put(out, static_cast<std::uint64_t>(s.size()));
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

inline void get(std::istream& in, std::string& s) {
  s.resize(get_size(in, 1));
  in.read(s.data(), static_cast<std::streamsize>(s.size()));
  if (!in) throw std::runtime_error("the writer's saved state ends early");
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

// The layout number a writer's state starts with.
inline void put_layout(std::ostream& out, std::uint32_t layout) { put(out, layout); }
inline void expect_layout(std::istream& in, std::uint32_t layout, const char* writer) {
  std::uint32_t saved = 0;
  get(in, saved);
  if (saved != layout)
    throw std::runtime_error(std::string("the ") + writer + " writer's saved state has layout " +
                             std::to_string(saved) + ", this build reads " + std::to_string(layout));
}

}  // namespace ovoid::output::state
