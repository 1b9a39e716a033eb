// Text of SVG and HTML output: numbers for coordinates and labels, and
// escaping of free text (titles, monitor names, status messages).
#pragma once
#include <cstdio>
#include <string>

namespace ovoid::output {

// Fixed-point text, e.g. a screen coordinate: svg_fixed(12.3456) == "12.35".
inline std::string svg_fixed(double v, int decimals = 2) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// A number for a reader (tick labels, tables): `digits` significant digits.
inline std::string short_number(double v, int digits = 4) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// Escapes text for element content and quoted attribute values of XML and
// HTML: & < > " '.
inline std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace ovoid::output
