// OpenSubdiv's OBJ tag lines "t NAME nints/nfloats/nstrings ints... floats... strings...".
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/mesh_data.h"

namespace linea::io::detail {

// A vertex or face index named by a tag. Tags may precede the vertices and
// faces they refer to, so these are checked once the whole file is read.
struct TagReference {
  std::int64_t index = 0;
  std::size_t line = 0;
  const char* tag = "";  // a string literal: "crease", "corner", "hole"
  bool is_face = false;
};

// Parses the tokens of one "t" line (tokens[0] == "t") into `mesh`; records
// the indices to check later in `references`. Throws Status::parse_error
// "NAME:LINE: ..." for malformed counts/values and hierarchical edits.
void parse_obj_tag(const std::vector<std::string_view>& tokens, const std::string& name,
                   std::size_t line, mesh::MeshData& mesh, std::vector<TagReference>& references);

// Throws Status::parse_error at the tag's line if an index is out of range.
void check_tag_references(const std::vector<TagReference>& references, const mesh::MeshData& mesh,
                          const std::string& name);

// The "interpolateboundary" value as OpenSubdiv and RenderMan number it:
// 0 none, 1 edge and corner, 2 edge only.
std::optional<mesh::BoundaryInterpolation> boundary_from_tag_value(std::int64_t value);
int boundary_tag_value(mesh::BoundaryInterpolation boundary);

}  // namespace linea::io::detail
