// Checks that MeshData is consistent enough to be written without out-of-range access.
#include "core/io/writer_checks.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "core/error.h"

namespace linea::io::detail {

namespace {

[[noreturn]] void fail(const char* format, const std::string& what) {
  throw Error(Status::invalid_mesh, std::string("cannot write ") + format + ": " + what);
}

}  // namespace

void check_writable(const mesh::MeshData& mesh, const char* format) {
  if (mesh.positions.size() % 3 != 0) {
    fail(format, "positions hold " + std::to_string(mesh.positions.size()) +
                     " values, not a multiple of 3");
  }
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!std::isfinite(mesh.positions[i])) {
      fail(format, "vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
    }
  }
  const auto vertex_count = static_cast<std::int64_t>(mesh.vertex_count());
  const auto in_range = [vertex_count](std::int32_t v) { return v >= 0 && v < vertex_count; };

  std::size_t loop_total = 0;
  for (std::size_t f = 0; f < mesh.face_sizes.size(); ++f) {
    if (mesh.face_sizes[f] < 3) {
      fail(format, "face " + std::to_string(f) + " has " + std::to_string(mesh.face_sizes[f]) +
                       " vertices; a face needs at least 3");
    }
    loop_total += static_cast<std::size_t>(mesh.face_sizes[f]);
  }
  if (loop_total != mesh.face_vertices.size()) {
    fail(format, "face sizes add up to " + std::to_string(loop_total) + " but there are " +
                     std::to_string(mesh.face_vertices.size()) + " face vertices");
  }
  std::size_t offset = 0;
  for (std::size_t f = 0; f < mesh.face_sizes.size(); ++f) {
    for (std::int32_t k = 0; k < mesh.face_sizes[f]; ++k, ++offset) {
      if (!in_range(mesh.face_vertices[offset])) {
        fail(format, "face " + std::to_string(f) + " refers to vertex " +
                         std::to_string(mesh.face_vertices[offset]) + " but the mesh has " +
                         std::to_string(vertex_count) + " vertices");
      }
    }
  }
  for (std::size_t i = 0; i < mesh.creases.size(); ++i) {
    const mesh::CreaseEdge& c = mesh.creases[i];
    if (!in_range(c.v0) || !in_range(c.v1)) {
      fail(format, "crease " + std::to_string(i) + " refers to a vertex outside 0.." +
                       std::to_string(vertex_count - 1));
    }
    if (!std::isfinite(c.sharpness)) {
      fail(format, "crease " + std::to_string(i) + " has a non-finite sharpness");
    }
  }
  for (std::size_t i = 0; i < mesh.corners.size(); ++i) {
    if (!in_range(mesh.corners[i].vertex)) {
      fail(format, "corner " + std::to_string(i) + " refers to vertex " +
                       std::to_string(mesh.corners[i].vertex) + " but the mesh has " +
                       std::to_string(vertex_count) + " vertices");
    }
    if (!std::isfinite(mesh.corners[i].sharpness)) {
      fail(format, "corner " + std::to_string(i) + " has a non-finite sharpness");
    }
  }
  const auto face_count = static_cast<std::int64_t>(mesh.face_count());
  for (std::int32_t h : mesh.holes) {
    if (h < 0 || h >= face_count) {
      fail(format, "hole refers to face " + std::to_string(h) + " but the mesh has " +
                       std::to_string(face_count) + " faces");
    }
  }
}

}  // namespace linea::io::detail
