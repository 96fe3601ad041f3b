// Plain arrays describing a control mesh with its creases: what readers produce and writers take.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace linea::mesh {

enum class Scheme { catmull_clark, loop, bilinear };

// OpenSubdiv's vertex boundary interpolation rules.
enum class BoundaryInterpolation { none, edge_only, edge_and_corner };

struct CreaseEdge {
  int32_t v0 = 0;
  int32_t v1 = 0;
  double sharpness = 0.0;
};

struct CornerVertex {
  int32_t vertex = 0;
  double sharpness = 0.0;
};

// A polygon mesh as flat arrays; indices are 0-based into positions.
struct MeshData {
  std::vector<double> positions;       // 3 doubles per vertex
  std::vector<int32_t> face_sizes;     // vertices per face
  std::vector<int32_t> face_vertices;  // concatenated face loops
  std::vector<CreaseEdge> creases;     // semi-sharp edges (sharpness > 0)
  std::vector<CornerVertex> corners;   // semi-sharp vertices (sharpness > 0)
  std::vector<int32_t> holes;          // faces tagged as holes
  // Set only when the source (e.g. an OBJ tag) said so explicitly.
  std::optional<Scheme> scheme;
  std::optional<BoundaryInterpolation> boundary;

  std::size_t vertex_count() const { return positions.size() / 3; }
  std::size_t face_count() const { return face_sizes.size(); }
};

}  // namespace linea::mesh
