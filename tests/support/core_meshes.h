// Converts the test meshes into core MeshData for the unit tests.
#pragma once

#include "core/mesh/mesh_data.h"
#include "support/test_meshes.h"

namespace linea::test {

inline mesh::MeshData to_mesh_data(const TestMesh& m) {
  mesh::MeshData data;
  data.positions = m.positions;
  data.face_sizes = m.face_sizes;
  data.face_vertices = m.face_vertices;
  return data;
}

}  // namespace linea::test
