// Base64 (RFC 4648, standard alphabet, '=' padding): the inline binary
// encoding of VTK XML files.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ovoid::output {

inline void base64_append(std::string& out, const unsigned char* bytes, std::size_t n) {
  static constexpr char alphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  out.reserve(out.size() + 4 * ((n + 2) / 3));
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (std::uint32_t{bytes[i + 1]} << 8) |
                            std::uint32_t{bytes[i + 2]};
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += alphabet[(v >> 6) & 63];
    out += alphabet[v & 63];
  }
  if (i == n) return;
  const bool two = i + 2 == n;
  const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (two ? std::uint32_t{bytes[i + 1]} << 8 : 0u);
  out += alphabet[(v >> 18) & 63];
  out += alphabet[(v >> 12) & 63];
  out += two ? alphabet[(v >> 6) & 63] : '=';
  out += '=';
}

inline std::string base64_encode(const void* data, std::size_t n) {
  std::string out;
  base64_append(out, static_cast<const unsigned char*>(data), n);
  return out;
}

// Decodes base64 text; whitespace is skipped. Throws std::invalid_argument on
// a character outside the alphabet, a truncated group or text after padding.
inline std::vector<unsigned char> base64_decode(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<unsigned char> out;
  std::uint32_t acc = 0;
  int have = 0, pad = 0;
  bool ended = false;  // a padded group closes the text
  for (char c : text) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (ended) throw std::invalid_argument("base64: text after the final padded group");
    const int v = c == '=' ? 0 : value(c);
    if (v < 0 || (pad > 0 && c != '=') || (c == '=' && have < 2))
      throw std::invalid_argument("base64: unexpected character");
    pad += c == '=';
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    if (++have < 4) continue;
    const unsigned char b[3] = {static_cast<unsigned char>(acc >> 16),
                                static_cast<unsigned char>(acc >> 8), static_cast<unsigned char>(acc)};
    out.insert(out.end(), b, b + 3 - pad);
    ended = pad > 0;
    acc = 0;
    have = 0;
  }
  if (have != 0) throw std::invalid_argument("base64: truncated text");
  return out;
}

}  // namespace ovoid::output
