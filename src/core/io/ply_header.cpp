// Parses and checks PLY headers.
#include "core/io/ply_header.h"

#include <limits>
#include <optional>

#include "core/io/io_errors.h"
#include "core/io/number_text.h"
#include "core/io/text_lines.h"

namespace linea::io::detail {

namespace {

std::optional<PlyType> type_from_name(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::int8;
  if (name == "uchar" || name == "uint8") return PlyType::uint8;
  if (name == "short" || name == "int16") return PlyType::int16;
  if (name == "ushort" || name == "uint16") return PlyType::uint16;
  if (name == "int" || name == "int32") return PlyType::int32;
  if (name == "uint" || name == "uint32") return PlyType::uint32;
  if (name == "float" || name == "float32") return PlyType::float32;
  if (name == "double" || name == "float64") return PlyType::float64;
  return std::nullopt;
}

class HeaderParser {
 public:
  HeaderParser(std::string_view bytes, const std::string& name) : lines_(bytes), name_(name) {}

  PlyHeader parse() {
    std::string_view line;
    if (!lines_.next(line) || (split_tokens(line, tokens_), tokens_.size() != 1) ||
        tokens_[0] != "ply") {
      throw_parse_error(name_, 1, "not a PLY file: the first line must be 'ply'");
    }
    bool has_format = false;
    bool ended = false;
    while (!ended && lines_.next(line)) {
      split_tokens(line, tokens_);
      if (tokens_.empty()) continue;
      const std::string_view keyword = tokens_[0];
      if (keyword == "comment" || keyword == "obj_info") continue;
      if (keyword == "format") {
        parse_format();
        has_format = true;
      } else if (keyword == "element") {
        parse_element();
      } else if (keyword == "property") {
        parse_property();
      } else if (keyword == "end_header") {
        ended = true;
      } else {
        fail("unexpected PLY header line " + quote(line) + " (is 'end_header' missing?)");
      }
    }
    if (!ended) fail("the PLY header has no 'end_header' line");
    if (!has_format) fail("the PLY header has no 'format' line");
    header_.end_header_line = lines_.line_number();
    header_.data_offset = lines_.offset();
    check_elements();
    return std::move(header_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw_parse_error(name_, lines_.line_number(), what);
  }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const {
    throw_parse_error(name_, line, what);
  }

  void parse_format() {
    if (tokens_.size() != 3 || tokens_[2] != "1.0") {
      fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
    }
    if (tokens_[1] == "ascii") {
      header_.encoding = PlyEncoding::ascii;
    } else if (tokens_[1] == "binary_little_endian") {
      header_.encoding = PlyEncoding::binary_little_endian;
    } else if (tokens_[1] == "binary_big_endian") {
      header_.encoding = PlyEncoding::binary_big_endian;
    } else {
      fail("unknown PLY format " + quote(tokens_[1]));
    }
  }

  void parse_element() {
    if (tokens_.size() != 3) fail("expected 'element NAME COUNT'");
    const std::optional<std::int64_t> count = parse_integer(tokens_[2]);
    if (!count || *count < 0 || *count > std::numeric_limits<std::int32_t>::max()) {
      fail("element count " + quote(tokens_[2]) + " is not a count");
    }
    for (const PlyElement& element : header_.elements) {
      if (element.name == tokens_[1]) fail("element " + quote(tokens_[1]) + " is declared twice");
    }
    PlyElement element;
    element.name = std::string(tokens_[1]);
    element.count = *count;
    element.line = lines_.line_number();
    header_.elements.push_back(std::move(element));
  }

  PlyType parse_type(std::string_view token) const {
    const std::optional<PlyType> type = type_from_name(token);
    if (!type) fail("unknown PLY property type " + quote(token));
    return *type;
  }

  void parse_property() {
    if (header_.elements.empty()) fail("property declared before any element");
    PlyProperty property;
    if (tokens_.size() == 5 && tokens_[1] == "list") {
      property.is_list = true;
      property.count_type = parse_type(tokens_[2]);
      if (!ply_type_is_integer(property.count_type)) {
        fail("the count type of list " + quote(tokens_[4]) + " must be an integer type");
      }
      property.type = parse_type(tokens_[3]);
      property.name = std::string(tokens_[4]);
    } else if (tokens_.size() == 3 && tokens_[1] != "list") {
      property.type = parse_type(tokens_[1]);
      property.name = std::string(tokens_[2]);
    } else {
      fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
    }
    header_.elements.back().properties.push_back(std::move(property));
  }

  void check_elements() const {
    const PlyElement* vertex = nullptr;
    for (const PlyElement& element : header_.elements) {
      if (element.name == "vertex") vertex = &element;
      if (element.name == "face") check_face_element(element);
    }
    if (!vertex) fail("the PLY header declares no 'vertex' element");
    for (const char* axis : {"x", "y", "z"}) {
      bool found = false;
      for (const PlyProperty& property : vertex->properties) {
        if (property.name == axis && !property.is_list) found = true;
      }
      if (!found) {
        fail_at(vertex->line,
                std::string("the 'vertex' element has no scalar property '") + axis + "'");
      }
    }
  }

  void check_face_element(const PlyElement& face) const {
    for (const PlyProperty& property : face.properties) {
      if (property.name == "vertex_indices" || property.name == "vertex_index") {
        if (!property.is_list || !ply_type_is_integer(property.type)) {
          fail_at(face.line,
                  "the 'face' property '" + property.name + "' must be a list of integers");
        }
        return;
      }
    }
    fail_at(face.line, "the 'face' element has no 'vertex_indices' list");
  }

  LineSplitter lines_;
  const std::string& name_;
  std::vector<std::string_view> tokens_;
  PlyHeader header_;
};

}  // namespace

PlyHeader parse_ply_header(std::string_view bytes, const std::string& name) {
  return HeaderParser(bytes, name).parse();
}

std::size_t ply_type_size(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 0;
}

bool ply_type_is_integer(PlyType type) {
  return type != PlyType::float32 && type != PlyType::float64;
}

}  // namespace linea::io::detail
