// Reads the Object File Format (OFF and its COFF/NOFF/STOFF variants) into MeshData.
#include <algorithm>
#include <cstdint>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/io/io_errors.h"
#include "core/io/mesh_io.h"
#include "core/io/number_text.h"
#include "core/io/text_lines.h"

namespace linea::io {

namespace {

using detail::throw_parse_error;

// What the header keyword says about the vertex lines.
struct OffVariant {
  bool recognised = false;
  bool extra_vertex_values = false;    // colours, normals or texture coordinates follow xyz
  bool unsupported_dimension = false;  // 4OFF or nOFF
};

// Header keywords are [ST][C][N][4][n]OFF.
OffVariant classify_header(std::string_view keyword) {
  OffVariant variant;
  constexpr std::string_view kOff = "OFF";
  if (keyword.size() < kOff.size() || keyword.substr(keyword.size() - kOff.size()) != kOff) {
    return variant;
  }
  std::string_view prefix = keyword.substr(0, keyword.size() - kOff.size());
  variant.extra_vertex_values = !prefix.empty();
  for (std::string_view part : {"ST", "C", "N", "4", "n"}) {
    if (prefix.substr(0, part.size()) == part) {
      if (part == "4" || part == "n") variant.unsupported_dimension = true;
      prefix.remove_prefix(part.size());
    }
  }
  variant.recognised = prefix.empty();
  return variant;
}

class OffParser {
 public:
  OffParser(std::string_view text, const std::string& name) : lines_(text), name_(name) {}

  mesh::MeshData parse() {
    if (!next_content_line()) throw_parse_error(name_, 1, "empty file; expected the 'OFF' header");
    const OffVariant variant = read_header();
    read_counts();
    for (std::int64_t i = 0; i < vertex_count_; ++i) read_vertex(i, variant);
    for (std::int64_t i = 0; i < face_count_; ++i) read_face(i);
    if (next_content_line()) {
      throw_parse_error(name_, line(),
                        "unexpected data after the " + std::to_string(face_count_) +
                            (face_count_ == 1 ? " face" : " faces") + " announced on line " +
                            std::to_string(counts_line_));
    }
    return std::move(mesh_);
  }

 private:
  std::size_t line() const { return lines_.line_number(); }

  // Advances to the next line with something besides whitespace and comments.
  bool next_content_line() {
    std::string_view text;
    while (lines_.next(text)) {
      detail::split_tokens(detail::strip_comment(text, '#'), tokens_);
      if (!tokens_.empty()) return true;
    }
    return false;
  }

  OffVariant read_header() {
    const OffVariant variant = classify_header(tokens_[0]);
    if (!variant.recognised) {
      throw_parse_error(name_, line(),
                        "expected the 'OFF' header, found " + detail::quote(tokens_[0]));
    }
    if (variant.unsupported_dimension) {
      throw Error(Status::unsupported, name_ + ":" + std::to_string(line()) + ": " +
                                           detail::quote(tokens_[0]) +
                                           " files (not 3-dimensional) are not supported");
    }
    if (tokens_.size() > 1 && tokens_[1] == "BINARY") {
      throw Error(Status::unsupported,
                  name_ + ":" + std::to_string(line()) + ": binary OFF is not supported");
    }
    // The counts may follow the keyword on the same line ("OFF 8 6 12").
    tokens_.erase(tokens_.begin());
    if (tokens_.empty() && !next_content_line()) {
      throw_parse_error(name_, line(), "the file ends before the 'vertices faces edges' counts");
    }
    return variant;
  }

  void read_counts() {
    counts_line_ = line();
    if (tokens_.size() != 3 && tokens_.size() != 2) {
      throw_parse_error(name_, line(),
                        "expected the counts 'vertices faces edges', found " +
                            std::to_string(tokens_.size()) + " values");
    }
    vertex_count_ = read_count(tokens_[0], "vertex count");
    face_count_ = read_count(tokens_[1], "face count");
    if (tokens_.size() == 3) read_count(tokens_[2], "edge count");  // unused, but must be a count
    mesh_.positions.reserve(
        static_cast<std::size_t>(std::min<std::int64_t>(vertex_count_, 1 << 20)) * 3);
  }

  std::int64_t read_count(std::string_view token, const char* what) {
    const std::int64_t count = detail::parse_integer_or_throw(token, name_, line(), what);
    if (count < 0 || count > std::numeric_limits<std::int32_t>::max()) {
      throw_parse_error(name_, line(),
                        std::string(what) + " " + detail::quote(token) + " is out of range");
    }
    return count;
  }

  [[noreturn]] void throw_early_end(std::int64_t read, std::int64_t announced, const char* what) {
    throw_parse_error(name_, counts_line_,
                      "the header announces " + std::to_string(announced) + " " + what +
                          " but the file ends after " + std::to_string(read));
  }

  void read_vertex(std::int64_t index, const OffVariant& variant) {
    if (!next_content_line()) throw_early_end(index, vertex_count_, "vertices");
    const bool count_ok = variant.extra_vertex_values ? tokens_.size() >= 3 : tokens_.size() == 3;
    if (!count_ok) {
      throw_parse_error(name_, line(),
                        "vertex " + std::to_string(index) + " needs 3 coordinates, found " +
                            std::to_string(tokens_.size()) + " values");
    }
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      const double value = detail::parse_finite(tokens_[i], name_, line(),
                                                i < 3 ? "vertex coordinate" : "vertex value");
      if (i < 3) mesh_.positions.push_back(value);
    }
  }

  // "n i0 ... in-1", possibly followed by a colour, which is ignored.
  void read_face(std::int64_t index) {
    if (!next_content_line()) throw_early_end(index, face_count_, "faces");
    const std::int64_t size =
        detail::parse_integer_or_throw(tokens_[0], name_, line(), "face vertex count");
    if (size < 3) {
      throw_parse_error(name_, line(),
                        "face has " + std::to_string(size) + " vertices; a face needs at least 3");
    }
    if (static_cast<std::uint64_t>(size) > tokens_.size() - 1) {
      throw_parse_error(name_, line(),
                        "face announces " + std::to_string(size) + " vertices but lists " +
                            std::to_string(tokens_.size() - 1));
    }
    for (std::int64_t k = 1; k <= size; ++k) {
      const std::string_view token = tokens_[static_cast<std::size_t>(k)];
      const std::int64_t v = detail::parse_integer_or_throw(token, name_, line(), "face vertex");
      if (v < 0 || v >= vertex_count_) {
        throw_parse_error(name_, line(),
                          "face refers to vertex " + std::to_string(v) + " but the file has " +
                              std::to_string(vertex_count_) +
                              " vertices (OFF indices are 0-based)");
      }
      mesh_.face_vertices.push_back(static_cast<std::int32_t>(v));
    }
    mesh_.face_sizes.push_back(static_cast<std::int32_t>(size));
  }

  detail::LineSplitter lines_;
  const std::string& name_;
  std::vector<std::string_view> tokens_;
  std::size_t counts_line_ = 0;
  std::int64_t vertex_count_ = 0;
  std::int64_t face_count_ = 0;
  mesh::MeshData mesh_;
};

}  // namespace

mesh::MeshData read_off(std::istream& in, const std::string& name) {
  const std::string text = detail::read_all(in, name);
  return OffParser(text, name).parse();
}

}  // namespace linea::io
