// Numbers as text that reads back to the same double (shortest round trip),
// for CSV and ascii VTK.
#pragma once
#include <charconv>
#include <cstdint>
#include <string>

namespace ovoid::output {

inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
inline void append_number(std::string& out, std::uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
inline std::string number_text(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace ovoid::output
