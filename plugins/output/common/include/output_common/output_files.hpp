// File names of the writers: every file sits directly in the run's output
// folder, named "<prefix><stem>.<ext>" or "<prefix><stem>_<step, 9 digits>.<ext>".
#pragma once
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "ovoid/plugin.hpp"

namespace ovoid::output {

// A prefix is part of a file name, never a path: letters, digits, '.', '_', '-',
// and not starting with '.' (no hidden files, no "..").
inline void check_prefix(const std::string& prefix) {
  for (char c : prefix) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok)
      throw std::invalid_argument("prefix '" + prefix +
                                  "' may hold only letters, digits, '.', '_' and '-' (it is part "
                                  "of a file name, not a path)");
  }
  if (!prefix.empty() && prefix.front() == '.')
    throw std::invalid_argument("prefix '" + prefix + "' must not start with '.'");
}

// The output folder of a writer; refuses an empty one so nothing lands in an
// arbitrary current directory.
inline std::string output_folder(const PluginContext& ctx, const char* writer) {
  if (ctx.output_dir.empty())
    throw std::invalid_argument(std::string("output writer '") + writer +
                                "' needs an output folder (PluginContext::output_dir is empty)");
  return ctx.output_dir;
}

inline std::string in_folder(const std::string& folder, const std::string& name) {
  return folder.back() == '/' ? folder + name : folder + "/" + name;
}

inline std::string step_file_name(const std::string& prefix, const std::string& stem,
                                  std::uint64_t step, const std::string& ext) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%09llu", static_cast<unsigned long long>(step));
  return prefix + stem + "_" + digits + "." + ext;
}

// The whole number that is all of [begin, end); none for anything else.
inline std::optional<std::uint64_t> whole_number(const char* begin, const char* end) {
  std::uint64_t n = 0;
  const auto r = std::from_chars(begin, end, n);
  if (begin == end || r.ec != std::errc() || r.ptr != end) return std::nullopt;
  return n;
}

// The step of a name made by step_file_name (the digits between its last '_'
// and its last '.'); none for another name.
inline std::optional<std::uint64_t> step_of_file_name(const std::string& name) {
  const auto dot = name.rfind('.');
  const auto underscore = name.rfind('_', dot);
  if (dot == std::string::npos || underscore == std::string::npos) return std::nullopt;
  return whole_number(name.data() + underscore + 1, name.data() + dot);
}

}  // namespace ovoid::output
