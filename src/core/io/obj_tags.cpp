// Parsing and checking of OpenSubdiv's OBJ tags (crease, corner, hole, interpolateboundary).
#include "core/io/obj_tags.h"

#include <limits>

#include "core/io/io_errors.h"
#include "core/io/number_text.h"

namespace linea::io::detail {

namespace {

// The counts and values of one tag line, already parsed.
struct TagValues {
  std::string_view name;
  std::vector<std::int64_t> ints;
  std::vector<double> floats;
  std::vector<std::string_view> strings;
};

bool is_hierarchical_edit(std::string_view tag) {
  return tag == "vertexedit" || tag == "edgeedit" || tag == "faceedit";
}

// "1 vertex", "3 vertices", "2 ints".
std::string plural(std::size_t n, const std::string& word) {
  if (n == 1) return "1 " + word;
  return std::to_string(n) + " " + (word == "vertex" ? std::string("vertices") : word + "s");
}

TagValues parse_values(const std::vector<std::string_view>& tokens, const std::string& name,
                       std::size_t line) {
  if (tokens.size() < 3) {
    throw_parse_error(name, line, "tag line needs a name and counts 'nints/nfloats/nstrings'");
  }
  TagValues tag;
  tag.name = tokens[1];
  const std::string label = "tag " + quote(tag.name);
  if (is_hierarchical_edit(tag.name)) {
    throw_parse_error(name, line, "hierarchical edit tag " + quote(tag.name) + " is not supported");
  }

  std::int64_t counts[3] = {0, 0, 0};
  std::string_view rest = tokens[2];
  for (int i = 0; i < 3; ++i) {
    const std::size_t slash = rest.find('/');
    const bool last = i == 2;
    if (last != (slash == std::string_view::npos)) rest = std::string_view();  // force failure
    const std::optional<std::int64_t> count = parse_integer(rest.substr(0, slash));
    // Bound the counts so that their sum cannot overflow.
    if (!count || *count < 0 || *count > std::numeric_limits<std::int32_t>::max()) {
      throw_parse_error(
          name, line,
          label + ": counts " + quote(tokens[2]) + " are not of the form nints/nfloats/nstrings");
    }
    counts[i] = *count;
    if (!last) rest.remove_prefix(slash + 1);
  }

  const std::size_t announced = static_cast<std::size_t>(counts[0] + counts[1] + counts[2]);
  const std::size_t present = tokens.size() - 3;
  if (announced != present) {
    throw_parse_error(name, line,
                      label + " announces " + plural(static_cast<std::size_t>(counts[0]), "int") +
                          ", " + plural(static_cast<std::size_t>(counts[1]), "float") + " and " +
                          plural(static_cast<std::size_t>(counts[2]), "string") + " (" +
                          plural(announced, "value") + ") but has " + plural(present, "value"));
  }
  std::size_t next = 3;
  for (std::int64_t i = 0; i < counts[0]; ++i) {
    tag.ints.push_back(parse_integer_or_throw(tokens[next++], name, line, label + " int"));
  }
  for (std::int64_t i = 0; i < counts[1]; ++i) {
    tag.floats.push_back(parse_finite(tokens[next++], name, line, label + " float"));
  }
  for (std::int64_t i = 0; i < counts[2]; ++i) tag.strings.push_back(tokens[next++]);
  return tag;
}

// A 0-based tag index as int32, recorded for the end-of-file range check.
std::int32_t reference(const TagValues& tag, std::int64_t index, bool is_face, const char* tag_name,
                       const std::string& name, std::size_t line,
                       std::vector<TagReference>& references) {
  const char* what = is_face ? "face" : "vertex";
  if (index < 0 || index > std::numeric_limits<std::int32_t>::max()) {
    throw_parse_error(name, line,
                      "tag " + quote(tag.name) + " refers to " + what + " " +
                          std::to_string(index) +
                          ", which is out of range (tag indices are 0-based)");
  }
  references.push_back({index, line, tag_name, is_face});
  return static_cast<std::int32_t>(index);
}

void expect_no_strings(const TagValues& tag, const std::string& name, std::size_t line) {
  if (!tag.strings.empty()) {
    throw_parse_error(name, line,
                      "tag " + quote(tag.name) + " takes no strings, found " +
                          std::to_string(tag.strings.size()));
  }
}

// OpenSubdiv clamps negative sharpness to 0, and 0 means smooth: neither is stored.
bool is_sharp(double sharpness) {
  return sharpness > 0.0;
}

// "crease": the ints are a chain of vertices v0 v1 ... vk giving k edges
// (RenderMan's definition); the floats are one sharpness for all edges or one
// per edge. OpenSubdiv's regression shapes only use single edges (2 ints),
// where this agrees with OpenSubdiv's own reader.
void parse_crease(const TagValues& tag, const std::string& name, std::size_t line,
                  mesh::MeshData& mesh, std::vector<TagReference>& references) {
  if (tag.ints.size() < 2) {
    throw_parse_error(
        name, line,
        "tag 'crease' needs at least 2 vertices, found " + std::to_string(tag.ints.size()));
  }
  const std::size_t edges = tag.ints.size() - 1;
  if (tag.floats.size() != 1 && tag.floats.size() != edges) {
    throw_parse_error(name, line,
                      "tag 'crease' with " + plural(tag.ints.size(), "vertex") + " (" +
                          plural(edges, "edge") + ") needs 1" +
                          (edges > 1 ? " or " + std::to_string(edges) : std::string()) +
                          " sharpness value" + (edges > 1 ? "s" : "") + ", found " +
                          std::to_string(tag.floats.size()));
  }
  expect_no_strings(tag, name, line);
  std::vector<std::int32_t> chain;
  for (std::int64_t v : tag.ints) {
    chain.push_back(reference(tag, v, false, "crease", name, line, references));
  }
  for (std::size_t e = 0; e < edges; ++e) {
    const double sharpness = tag.floats.size() == 1 ? tag.floats[0] : tag.floats[e];
    if (is_sharp(sharpness)) mesh.creases.push_back({chain[e], chain[e + 1], sharpness});
  }
}

void parse_corner(const TagValues& tag, const std::string& name, std::size_t line,
                  mesh::MeshData& mesh, std::vector<TagReference>& references) {
  if (tag.ints.empty()) throw_parse_error(name, line, "tag 'corner' needs at least 1 vertex");
  if (tag.floats.size() != 1 && tag.floats.size() != tag.ints.size()) {
    throw_parse_error(
        name, line,
        "tag 'corner' with " + plural(tag.ints.size(), "vertex") + " needs 1" +
            (tag.ints.size() > 1 ? " or " + std::to_string(tag.ints.size()) : std::string()) +
            " sharpness value" + (tag.ints.size() > 1 ? "s" : "") + ", found " +
            std::to_string(tag.floats.size()));
  }
  expect_no_strings(tag, name, line);
  for (std::size_t i = 0; i < tag.ints.size(); ++i) {
    const std::int32_t v = reference(tag, tag.ints[i], false, "corner", name, line, references);
    const double sharpness = tag.floats.size() == 1 ? tag.floats[0] : tag.floats[i];
    if (is_sharp(sharpness)) mesh.corners.push_back({v, sharpness});
  }
}

void parse_hole(const TagValues& tag, const std::string& name, std::size_t line,
                mesh::MeshData& mesh, std::vector<TagReference>& references) {
  if (!tag.floats.empty()) {
    throw_parse_error(name, line,
                      "tag 'hole' takes no floats, found " + std::to_string(tag.floats.size()));
  }
  expect_no_strings(tag, name, line);
  for (std::int64_t f : tag.ints) {
    mesh.holes.push_back(reference(tag, f, true, "hole", name, line, references));
  }
}

void parse_interpolate_boundary(const TagValues& tag, const std::string& name, std::size_t line,
                                mesh::MeshData& mesh) {
  if (tag.ints.size() != 1 || !tag.floats.empty() || !tag.strings.empty()) {
    throw_parse_error(name, line, "tag 'interpolateboundary' needs exactly 1 int (counts 1/0/0)");
  }
  const std::optional<mesh::BoundaryInterpolation> boundary = boundary_from_tag_value(tag.ints[0]);
  if (!boundary) {
    throw_parse_error(name, line,
                      "tag 'interpolateboundary' value " + std::to_string(tag.ints[0]) +
                          " is not 0 (none), 1 (edge and corner) or 2 (edge only)");
  }
  mesh.boundary = boundary;
}

}  // namespace

void parse_obj_tag(const std::vector<std::string_view>& tokens, const std::string& name,
                   std::size_t line, mesh::MeshData& mesh, std::vector<TagReference>& references) {
  const TagValues tag = parse_values(tokens, name, line);
  if (tag.name == "crease") {
    parse_crease(tag, name, line, mesh, references);
  } else if (tag.name == "corner") {
    parse_corner(tag, name, line, mesh, references);
  } else if (tag.name == "hole") {
    parse_hole(tag, name, line, mesh, references);
  } else if (tag.name == "interpolateboundary") {
    parse_interpolate_boundary(tag, name, line, mesh);
  }
  // Other tags (smoothtriangles, creasemethod, facevaryinginterpolateboundary,
  // and any OBJ dialect's own) carry nothing MeshData holds: accepted, ignored.
}

void check_tag_references(const std::vector<TagReference>& references, const mesh::MeshData& mesh,
                          const std::string& name) {
  const auto vertex_count = static_cast<std::int64_t>(mesh.vertex_count());
  const auto face_count = static_cast<std::int64_t>(mesh.face_count());
  for (const TagReference& ref : references) {
    const std::int64_t limit = ref.is_face ? face_count : vertex_count;
    if (ref.index >= limit) {
      const char* what = ref.is_face ? "face" : "vertex";
      throw_parse_error(
          name, ref.line,
          std::string("tag '") + ref.tag + "' refers to " + what + " " + std::to_string(ref.index) +
              " but the file has " +
              plural(static_cast<std::size_t>(limit), ref.is_face ? "face" : "vertex") +
              " (tag indices are 0-based)");
    }
  }
}

std::optional<mesh::BoundaryInterpolation> boundary_from_tag_value(std::int64_t value) {
  switch (value) {
    case 0:
      return mesh::BoundaryInterpolation::none;
    case 1:
      return mesh::BoundaryInterpolation::edge_and_corner;
    case 2:
      return mesh::BoundaryInterpolation::edge_only;
    default:
      return std::nullopt;
  }
}

int boundary_tag_value(mesh::BoundaryInterpolation boundary) {
  switch (boundary) {
    case mesh::BoundaryInterpolation::none:
      return 0;
    case mesh::BoundaryInterpolation::edge_and_corner:
      return 1;
    case mesh::BoundaryInterpolation::edge_only:
      return 2;
  }
  return 2;
}

}  // namespace linea::io::detail
