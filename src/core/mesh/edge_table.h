// A sorted table of the directed edges of flat face arrays, for topology checks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace linea::mesh {

// A corner of a face: the face and the position of the vertex in its loop.
struct Corner {
  std::size_t face = 0;
  int32_t index = 0;
};

// Random access to face loops of flat arrays, with wrap-around indices.
class FaceCorners {
 public:
  FaceCorners(const std::vector<int32_t>& face_sizes, const std::vector<int32_t>& face_vertices);
  int32_t vertex(std::size_t face, int32_t index) const;

 private:
  const std::vector<int32_t>& sizes_;
  const std::vector<int32_t>& vertices_;
  std::vector<std::size_t> offsets_;
};

// Every directed edge a->b of the faces, with the face and corner of a.
// Sorting instead of hashing keeps a million-face mesh cheap to check.
class EdgeTable {
 public:
  struct Entry {
    uint64_t key;  // (a << 32) | b
    std::size_t face;
    int32_t corner;
  };
  struct Problem {
    enum Kind { more_than_two_faces, same_direction } kind;
    int32_t v0, v1;
    std::size_t face0, face1;
  };

  EdgeTable(const std::vector<int32_t>& face_sizes, const std::vector<int32_t>& face_vertices);

  // The face holding the directed edge a->b, if any.
  std::optional<Entry> face_of(int32_t a, int32_t b) const;
  bool has_edge(int32_t a, int32_t b) const { return face_of(a, b) || face_of(b, a); }
  // Non-manifold and inconsistently oriented edges, in input order.
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Entry> entries_;
  std::vector<Problem> problems_;
};

}  // namespace linea::mesh
