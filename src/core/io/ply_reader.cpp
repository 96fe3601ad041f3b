// Reads PLY files (ASCII, binary little and big endian) into MeshData.
//
// This is a reader of our own rather than OpenMesh's PLY reader driven
// through an OpenMesh::IO::BaseImporter, because OpenMesh 9's reader cannot
// deliver the raw data faithfully: it reads every coordinate into a Vec3f,
// so double coordinates lose precision (0.1 arrives as 0.10000000149011612
// and write→read is no longer exact); on a truncated ASCII file it reports
// success and invents faces from stale values; and it reads indices as
// unsigned without any check. Faces are kept as given (no triangulation, no
// half-edge mesh), so non-manifold input reaches the topology checker intact.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/io_errors.h"
#include "core/io/mesh_io.h"
#include "core/io/number_text.h"
#include "core/io/ply_header.h"
#include "core/io/text_lines.h"

namespace linea::io {

namespace {

using detail::PlyElement;
using detail::PlyProperty;
using detail::PlyType;

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// Which properties of the vertex and face elements carry the mesh.
struct Roles {
  std::size_t x = kNone, y = kNone, z = kNone;  // property indices in "vertex"
  std::size_t face_indices = kNone;             // property index in "face"
};

Roles find_roles(const detail::PlyHeader& header) {
  Roles roles;
  for (const PlyElement& element : header.elements) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (element.name == "vertex" && !property.is_list) {
        if (property.name == "x") roles.x = p;
        if (property.name == "y") roles.y = p;
        if (property.name == "z") roles.z = p;
      }
      if (element.name == "face" && roles.face_indices == kNone &&
          (property.name == "vertex_indices" || property.name == "vertex_index")) {
        roles.face_indices = p;
      }
    }
  }
  return roles;
}

std::int64_t vertex_count_of(const detail::PlyHeader& header) {
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex") return element.count;
  }
  return 0;
}

std::string plural_element(const PlyElement& element) {
  if (element.name == "vertex") return "vertices";
  return element.name + "s";
}

// The decoding shared by both encodings: one element instance at a time.
class PlyReader {
 public:
  PlyReader(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  mesh::MeshData read() {
    header_ = detail::parse_ply_header(bytes_, name_);
    roles_ = find_roles(header_);
    vertex_count_ = vertex_count_of(header_);
    // Counts come from the file; cap the up-front reservation.
    const auto reserve = static_cast<std::size_t>(std::min<std::int64_t>(vertex_count_, 1 << 20));
    mesh_.positions.reserve(3 * reserve);
    if (header_.encoding == detail::PlyEncoding::ascii) {
      read_ascii();
    } else {
      read_binary(header_.encoding == detail::PlyEncoding::binary_big_endian);
    }
    return std::move(mesh_);
  }

 private:
  // ---- errors: a line for ASCII, the element and its index for binary data.
  [[noreturn]] void fail(const std::string& what) const {
    if (ascii_) detail::throw_parse_error(name_, line_, what);
    detail::throw_parse_error(name_, element_->name + " " + std::to_string(index_) + ": " + what);
  }

  // ---- the meaning of values, whatever the encoding.
  bool is_vertex() const { return element_->name == "vertex"; }
  bool is_face() const { return element_->name == "face"; }

  void begin_instance(const PlyElement& element, std::int64_t index) {
    element_ = &element;
    index_ = index;
    xyz_[0] = xyz_[1] = xyz_[2] = 0.0;
    face_.clear();
  }

  void scalar_value(std::size_t property, double value) {
    if (!is_vertex()) return;
    const int axis = property == roles_.x   ? 0
                     : property == roles_.y ? 1
                     : property == roles_.z ? 2
                                            : -1;
    if (axis < 0) return;
    if (!std::isfinite(value)) {
      fail(std::string("coordinate ") + "xyz"[axis] + " is not a finite number");
    }
    xyz_[axis] = value;
  }

  bool is_face_list(std::size_t property) const {
    return is_face() && property == roles_.face_indices;
  }

  void list_count(std::size_t property, std::int64_t count) {
    if (count < 0) fail("list '" + element_->properties[property].name + "' has a negative length");
    if (is_face_list(property) && count < 3) {
      fail("face has " + std::to_string(count) + (count == 1 ? " vertex" : " vertices") +
           "; a face needs at least 3");
    }
  }

  void face_index(std::int64_t v) {
    if (v < 0 || v >= vertex_count_) {
      fail("face refers to vertex " + std::to_string(v) + " but the file has " +
           std::to_string(vertex_count_) + " vertices");
    }
    face_.push_back(static_cast<std::int32_t>(v));
  }

  void end_instance() {
    if (is_vertex()) {
      mesh_.positions.insert(mesh_.positions.end(), xyz_, xyz_ + 3);
    } else if (is_face()) {
      mesh_.face_sizes.push_back(static_cast<std::int32_t>(face_.size()));
      mesh_.face_vertices.insert(mesh_.face_vertices.end(), face_.begin(), face_.end());
    }
  }

  // ---- ASCII: one element instance per line.
  void read_ascii() {
    ascii_ = true;
    detail::LineSplitter lines(bytes_.substr(header_.data_offset), header_.end_header_line + 1);
    for (const PlyElement& element : header_.elements) {
      for (std::int64_t i = 0; i < element.count; ++i) {
        if (!next_content_line(lines)) {
          detail::throw_parse_error(name_, lines.line_number(),
                                    "the file ends after " + std::to_string(i) + " of the " +
                                        std::to_string(element.count) + " " +
                                        plural_element(element) + " announced on line " +
                                        std::to_string(element.line));
        }
        begin_instance(element, i);
        read_ascii_instance();
        end_instance();
      }
    }
    if (next_content_line(lines)) {
      fail("unexpected data after the last element the header announces");
    }
  }

  bool next_content_line(detail::LineSplitter& lines) {
    std::string_view text;
    while (lines.next(text)) {
      detail::split_tokens(text, tokens_);
      if (!tokens_.empty()) {
        line_ = lines.line_number();
        return true;
      }
    }
    return false;
  }

  std::string_view take_token(std::size_t& next) {
    if (next >= tokens_.size()) {
      fail(element_->name + " " + std::to_string(index_) +
           " has too few values for its properties");
    }
    return tokens_[next++];
  }

  // Any number; whether it must be finite depends on what it means.
  double ascii_number(std::string_view token) const {
    const std::optional<double> value = detail::parse_double(token);
    if (!value) fail("value " + detail::quote(token) + " is not a number");
    return *value;
  }

  void read_ascii_instance() {
    std::size_t next = 0;
    for (std::size_t p = 0; p < element_->properties.size(); ++p) {
      const PlyProperty& property = element_->properties[p];
      if (!property.is_list) {
        scalar_value(p, ascii_number(take_token(next)));
        continue;
      }
      const std::int64_t count =
          detail::parse_integer_or_throw(take_token(next), name_, line_, "list length");
      list_count(p, count);
      for (std::int64_t k = 0; k < count; ++k) {
        const std::string_view token = take_token(next);
        if (is_face_list(p)) {
          face_index(detail::parse_integer_or_throw(token, name_, line_, "face vertex"));
        } else {
          ascii_number(token);
        }
      }
    }
    if (next != tokens_.size()) {
      fail(element_->name + " " + std::to_string(index_) + " has " +
           std::to_string(tokens_.size() - next) + " values more than its properties declare");
    }
  }

  // ---- binary: fixed-size values in the file's byte order.
  void read_binary(bool big_endian) {
    ascii_ = false;
    big_endian_ = big_endian;
    position_ = header_.data_offset;
    for (const PlyElement& element : header_.elements) {
      for (std::int64_t i = 0; i < element.count; ++i) {
        begin_instance(element, i);
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const PlyProperty& property = element.properties[p];
          if (!property.is_list) {
            scalar_value(p, read_real(property.type));
            continue;
          }
          const std::int64_t count = read_integer(property.count_type);
          list_count(p, count);
          if (!is_face_list(p)) {
            skip(static_cast<std::uint64_t>(count) * detail::ply_type_size(property.type));
            continue;
          }
          for (std::int64_t k = 0; k < count; ++k) face_index(read_integer(property.type));
        }
        end_instance();
      }
    }
    // Bytes after the last element are ignored: some writers pad binary files.
  }

  void require(std::uint64_t size) {
    if (size > bytes_.size() - position_) {
      fail("unexpected end of file (truncated binary data; the header announces " +
           std::to_string(element_->count) + " " + plural_element(*element_) + ")");
    }
  }

  void skip(std::uint64_t size) {
    require(size);
    position_ += static_cast<std::size_t>(size);
  }

  // The value's bits, assembled in the file's byte order.
  std::uint64_t read_bits(std::size_t size) {
    require(size);
    std::uint64_t bits = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const auto byte =
          static_cast<unsigned char>(bytes_[position_ + (big_endian_ ? i : size - 1 - i)]);
      bits = (bits << 8) | byte;
    }
    position_ += size;
    return bits;
  }

  double read_real(PlyType type) {
    if (type == PlyType::float32) {
      const auto bits = static_cast<std::uint32_t>(read_bits(4));
      float value;
      std::memcpy(&value, &bits, sizeof value);
      return value;
    }
    if (type == PlyType::float64) {
      const std::uint64_t bits = read_bits(8);
      double value;
      std::memcpy(&value, &bits, sizeof value);
      return value;
    }
    return static_cast<double>(read_integer(type));
  }

  std::int64_t read_integer(PlyType type) {
    const std::uint64_t bits = read_bits(detail::ply_type_size(type));
    switch (type) {
      case PlyType::int8:
        return static_cast<std::int8_t>(bits);
      case PlyType::uint8:
        return static_cast<std::uint8_t>(bits);
      case PlyType::int16:
        return static_cast<std::int16_t>(bits);
      case PlyType::uint16:
        return static_cast<std::uint16_t>(bits);
      case PlyType::int32:
        return static_cast<std::int32_t>(bits);
      case PlyType::uint32:
        return static_cast<std::uint32_t>(bits);
      case PlyType::float32:
      case PlyType::float64:
        break;  // the header check keeps floats out of counts and indices
    }
    fail("a count or index has a floating-point type");
  }

  std::string_view bytes_;
  const std::string& name_;
  detail::PlyHeader header_;
  Roles roles_;
  std::int64_t vertex_count_ = 0;
  mesh::MeshData mesh_;

  bool ascii_ = true;
  std::size_t line_ = 0;
  std::vector<std::string_view> tokens_;
  bool big_endian_ = false;
  std::size_t position_ = 0;

  const PlyElement* element_ = nullptr;
  std::int64_t index_ = 0;
  double xyz_[3] = {0.0, 0.0, 0.0};
  std::vector<std::int32_t> face_;
};

}  // namespace

mesh::MeshData read_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) detail::throw_open_error(path, false, errno);
  const std::string bytes = detail::read_all(in, path);
  return PlyReader(bytes, path).read();
}

}  // namespace linea::io
