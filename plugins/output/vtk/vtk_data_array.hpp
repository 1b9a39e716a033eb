// One VTK XML <DataArray> element, ascii or inline binary. Binary is
// format="binary": base64 of one block holding a UInt64 byte count followed
// by the raw values in host byte order (the file's header_type="UInt64" and
// byte_order say so); ParaView and VTK read it without any plugin.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "output_common/base64.hpp"
#include "output_common/number_text.hpp"

namespace ovoid::output {

enum class VtkEncoding { ascii, binary };

template <class T> const char* vtk_type_name();
template <> inline const char* vtk_type_name<double>() { return "Float64"; }
template <> inline const char* vtk_type_name<std::uint32_t>() { return "UInt32"; }
template <> inline const char* vtk_type_name<std::uint64_t>() { return "UInt64"; }
template <> inline const char* vtk_type_name<std::int64_t>() { return "Int64"; }

// "LittleEndian" or "BigEndian": the order raw values are written in.
inline const char* host_byte_order() {
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1 ? "LittleEndian" : "BigEndian";
}

// The opening tag of a VTK XML file of the given type (PolyData, ImageData).
inline std::string vtk_file_open(const char* type) {
  return std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"") + type +
         "\" version=\"1.0\" byte_order=\"" + host_byte_order() + "\" header_type=\"UInt64\">\n";
}

template <class T>
void append_values_ascii(std::string& out, const std::vector<T>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += i % 9 == 0 ? "\n" : " ";
    if constexpr (std::is_floating_point_v<T>) append_number(out, static_cast<double>(values[i]));
    else append_number(out, static_cast<std::uint64_t>(values[i]));
  }
  out += '\n';
}

template <class T>
void append_values_binary(std::string& out, const std::vector<T>& values) {
  const std::uint64_t bytes = values.size() * sizeof(T);
  std::vector<unsigned char> block(sizeof bytes + bytes);
  std::memcpy(block.data(), &bytes, sizeof bytes);
  if (bytes) std::memcpy(block.data() + sizeof bytes, values.data(), bytes);
  base64_append(out, block.data(), block.size());
}

// Appends <DataArray type=.. Name=.. NumberOfComponents=.. format=..>; values
// are tuples of `components` numbers, tuple after tuple.
template <class T>
void append_data_array(std::string& out, const std::string& name, int components,
                       const std::vector<T>& values, VtkEncoding encoding,
                       const std::string& extra_attributes = "") {
  out += "<DataArray type=\"";
  out += vtk_type_name<T>();
  out += "\" Name=\"" + name + "\" NumberOfComponents=\"" + std::to_string(components) + "\"" +
         extra_attributes + " format=\"" + (encoding == VtkEncoding::binary ? "binary" : "ascii") + "\">";
  if (encoding == VtkEncoding::binary) append_values_binary(out, values);
  else append_values_ascii(out, values);
  out += "</DataArray>\n";
}

}  // namespace ovoid::output
