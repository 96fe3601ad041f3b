// A sorted table of the directed edges of flat face arrays, for topology checks.
#include "core/mesh/edge_table.h"

#include <algorithm>

namespace linea::mesh {
namespace {

uint64_t edge_key(int32_t a, int32_t b) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

}  // namespace

FaceCorners::FaceCorners(const std::vector<int32_t>& face_sizes,
                         const std::vector<int32_t>& face_vertices)
    : sizes_(face_sizes), vertices_(face_vertices), offsets_(face_sizes.size()) {
  std::size_t offset = 0;
  for (std::size_t f = 0; f < face_sizes.size(); ++f) {
    offsets_[f] = offset;
    offset += static_cast<std::size_t>(face_sizes[f]);
  }
}

int32_t FaceCorners::vertex(std::size_t face, int32_t index) const {
  const int32_t n = sizes_[face];
  return vertices_[offsets_[face] + static_cast<std::size_t>(((index % n) + n) % n)];
}

EdgeTable::EdgeTable(const std::vector<int32_t>& face_sizes,
                     const std::vector<int32_t>& face_vertices) {
  entries_.reserve(face_vertices.size());
  std::size_t offset = 0;
  for (std::size_t f = 0; f < face_sizes.size(); ++f) {
    const int32_t n = face_sizes[f];
    for (int32_t k = 0; k < n; ++k) {
      const int32_t a = face_vertices[offset + k];
      const int32_t b = face_vertices[offset + (k + 1) % n];
      entries_.push_back({edge_key(a, b), f, k});
    }
    offset += static_cast<std::size_t>(n);
  }
  std::sort(entries_.begin(), entries_.end(), [](const Entry& x, const Entry& y) {
    return x.key < y.key || (x.key == y.key && x.face < y.face);
  });
  for (std::size_t i = 0; i + 1 < entries_.size(); ++i) {
    if (entries_[i].key == entries_[i + 1].key) {
      const auto a = static_cast<int32_t>(entries_[i].key >> 32);
      const auto b = static_cast<int32_t>(entries_[i].key & 0xffffffffu);
      problems_.push_back({Problem::same_direction, a, b, entries_[i].face, entries_[i + 1].face});
    }
  }
  // More than two faces on one undirected edge shows up as a repeated
  // direction too; report it as the more precise problem when it is one.
  for (auto& problem : problems_) {
    const auto range = [&](int32_t a, int32_t b) {
      const uint64_t key = edge_key(a, b);
      const auto lo = std::lower_bound(entries_.begin(), entries_.end(), key,
                                       [](const Entry& e, uint64_t k) { return e.key < k; });
      const auto hi = std::upper_bound(entries_.begin(), entries_.end(), key,
                                       [](uint64_t k, const Entry& e) { return k < e.key; });
      return static_cast<std::size_t>(hi - lo);
    };
    if (range(problem.v0, problem.v1) + range(problem.v1, problem.v0) > 2)
      problem.kind = Problem::more_than_two_faces;
  }
  std::sort(problems_.begin(), problems_.end(),
            [](const Problem& x, const Problem& y) { return x.face1 < y.face1; });
}

std::optional<EdgeTable::Entry> EdgeTable::face_of(int32_t a, int32_t b) const {
  const uint64_t key = edge_key(a, b);
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), key,
                                   [](const Entry& e, uint64_t k) { return e.key < k; });
  if (it == entries_.end() || it->key != key) return std::nullopt;
  return *it;
}

}  // namespace linea::mesh
