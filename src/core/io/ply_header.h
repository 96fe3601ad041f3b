// The PLY header: encoding, elements and their properties, checked for what a mesh needs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace linea::io::detail {

enum class PlyEncoding { ascii, binary_little_endian, binary_big_endian };

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;  // the value type (items, for a list)
  bool is_list = false;
  PlyType count_type = PlyType::uint8;  // only for lists
};

struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  std::vector<PlyProperty> properties;
  std::size_t line = 0;  // where the element is declared
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;      // first byte after "end_header\n"
  std::size_t end_header_line = 0;  // the data of an ASCII file starts on the next line
};

// Parses and checks the header at the start of `bytes`. Throws
// Status::parse_error "NAME:LINE: ..." when the magic, the format line or
// end_header is missing, a line is malformed, there is no vertex element
// with x, y and z, or a face element lacks an integer vertex_indices list.
PlyHeader parse_ply_header(std::string_view bytes, const std::string& name);

// Size in bytes of one value in binary data.
std::size_t ply_type_size(PlyType type);
bool ply_type_is_integer(PlyType type);

}  // namespace linea::io::detail
