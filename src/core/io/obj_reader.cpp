// Reads Wavefront OBJ (v, f and OpenSubdiv's t tags) into MeshData.
#include <cstdint>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/io_errors.h"
#include "core/io/mesh_io.h"
#include "core/io/number_text.h"
#include "core/io/obj_tags.h"
#include "core/io/text_lines.h"

namespace linea::io {

namespace {

using detail::throw_parse_error;

constexpr std::int64_t kMaxIndex = std::numeric_limits<std::int32_t>::max();

class ObjParser {
 public:
  explicit ObjParser(const std::string& name) : name_(name) {}

  mesh::MeshData parse(std::string_view text) {
    detail::LineSplitter lines(text);
    std::string_view line;
    std::vector<std::string_view> tokens;
    while (lines.next(line)) {
      line_ = lines.line_number();
      detail::split_tokens(detail::strip_comment(line, '#'), tokens);
      if (tokens.empty()) continue;
      const std::string_view keyword = tokens[0];
      if (keyword == "v") {
        parse_vertex(tokens);
      } else if (keyword == "f") {
        parse_face(tokens);
      } else if (keyword == "t") {
        detail::parse_obj_tag(tokens, name_, line_, mesh_, tag_references_);
      }
      // OBJ has many more statements (vt, vn, g, o, s, usemtl, mtllib, l, p,
      // curves, ...); none of them describes the control mesh, so all are skipped.
    }
    check_face_indices();
    detail::check_tag_references(tag_references_, mesh_, name_);
    return std::move(mesh_);
  }

 private:
  std::int64_t vertex_count() const {
    return static_cast<std::int64_t>(mesh_.positions.size() / 3);
  }

  // "v x y z", optionally followed by w or by an r g b colour.
  void parse_vertex(const std::vector<std::string_view>& tokens) {
    const std::size_t values = tokens.size() - 1;
    if (values != 3 && values != 4 && values != 6) {
      throw_parse_error(name_, line_,
                        "vertex needs 3 coordinates (x y z, optionally w or r g b), found " +
                            std::to_string(values));
    }
    if (vertex_count() >= kMaxIndex) throw_parse_error(name_, line_, "too many vertices");
    for (std::size_t i = 1; i <= values; ++i) {
      const double value = detail::parse_finite(tokens[i], name_, line_,
                                                i <= 3 ? "vertex coordinate" : "vertex value");
      if (i <= 3) mesh_.positions.push_back(value);
    }
  }

  // "f a b c ...", each corner "v", "v/t", "v//n" or "v/t/n".
  void parse_face(const std::vector<std::string_view>& tokens) {
    const std::size_t corners = tokens.size() - 1;
    // A face of fewer than 3 vertices is no polygon in any of the formats;
    // rejected here, where the line number is still known.
    if (corners < 3) {
      throw_parse_error(name_, line_,
                        "face has " + std::to_string(corners) +
                            (corners == 1 ? " vertex" : " vertices") + "; a face needs at least 3");
    }
    if (corners > static_cast<std::size_t>(kMaxIndex)) {
      throw_parse_error(name_, line_, "face has too many vertices");
    }
    for (std::size_t i = 1; i <= corners; ++i) {
      mesh_.face_vertices.push_back(parse_corner(tokens[i]));
    }
    mesh_.face_sizes.push_back(static_cast<std::int32_t>(corners));
    face_lines_.push_back(line_);
  }

  std::int32_t parse_corner(std::string_view token) {
    const std::size_t first_slash = token.find('/');
    const std::string_view vertex_part = token.substr(0, first_slash);
    if (first_slash != std::string_view::npos) check_attribute_indices(token, first_slash);

    const std::optional<std::int64_t> index = detail::parse_integer(vertex_part);
    if (!index) {
      throw_parse_error(name_, line_,
                        "face vertex " + detail::quote(token) +
                            " is not an index (expected v, v/t, v//n or v/t/n)");
    }
    if (*index == 0) {
      throw_parse_error(
          name_, line_,
          "face vertex " + detail::quote(token) + " uses index 0; OBJ indices start at 1");
    }
    if (*index < 0) {
      // Relative to the vertices read so far: -1 is the latest one.
      const std::int64_t resolved = vertex_count() + *index;
      if (resolved < 0) {
        throw_parse_error(name_, line_,
                          "face vertex " + detail::quote(token) +
                              " reaches before the first vertex (only " +
                              std::to_string(vertex_count()) + " vertices so far)");
      }
      return static_cast<std::int32_t>(resolved);
    }
    if (*index > kMaxIndex) {
      throw_parse_error(name_, line_, "face vertex " + detail::quote(token) + " is out of range");
    }
    // Checked against the final vertex count in check_face_indices().
    return static_cast<std::int32_t>(*index - 1);
  }

  // The texture and normal parts are not kept, but they must still be indices.
  void check_attribute_indices(std::string_view token, std::size_t first_slash) {
    const std::string_view rest = token.substr(first_slash + 1);
    const std::size_t second_slash = rest.find('/');
    const std::string_view texture = rest.substr(0, second_slash);
    const bool has_normal = second_slash != std::string_view::npos;
    const std::string_view normal = has_normal ? rest.substr(second_slash + 1) : std::string_view();
    const auto is_index = [](std::string_view part) {
      const std::optional<std::int64_t> value = detail::parse_integer(part);
      return value && *value != 0;
    };
    const bool ok =
        has_normal ? (texture.empty() || is_index(texture)) && is_index(normal) : is_index(texture);
    if (!ok) {
      throw_parse_error(
          name_, line_,
          "face vertex " + detail::quote(token) + " is malformed (expected v, v/t, v//n or v/t/n)");
    }
  }

  void check_face_indices() const {
    const std::int64_t count = vertex_count();
    std::size_t offset = 0;
    for (std::size_t f = 0; f < mesh_.face_sizes.size(); ++f) {
      for (std::int32_t k = 0; k < mesh_.face_sizes[f]; ++k, ++offset) {
        const std::int32_t v = mesh_.face_vertices[offset];
        if (v >= count) {
          throw_parse_error(name_, face_lines_[f],
                            "face refers to vertex " + std::to_string(std::int64_t{v} + 1) +
                                " but the file has " + std::to_string(count) + " vertices");
        }
      }
    }
  }

  const std::string& name_;
  std::size_t line_ = 0;
  mesh::MeshData mesh_;
  std::vector<std::size_t> face_lines_;
  std::vector<detail::TagReference> tag_references_;
};

}  // namespace

mesh::MeshData read_obj(std::istream& in, const std::string& name) {
  const std::string text = detail::read_all(in, name);
  return ObjParser(name).parse(text);
}

}  // namespace linea::io
