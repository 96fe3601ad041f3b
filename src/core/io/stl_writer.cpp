// Writes MeshData as binary STL: polygons fan-triangulated, facet normals computed.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <string>

#include "core/error.h"
#include "core/io/mesh_io.h"
#include "core/io/writer_checks.h"

namespace linea::io {

namespace {

using Vec3 = std::array<double, 3>;

Vec3 vertex(const mesh::MeshData& mesh, std::int32_t v) {
  const std::size_t i = 3 * static_cast<std::size_t>(v);
  return {mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]};
}

// The unit normal of triangle abc (right-hand rule); zero if it is degenerate,
// which STL readers take as "compute it yourself".
Vec3 facet_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const Vec3 w = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  Vec3 n = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(length > 0.0) || !std::isfinite(length)) return {0.0, 0.0, 0.0};
  for (double& component : n) component /= length;
  return n;
}

// STL is little-endian whatever the host is.
void put_u32(char* out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((value >> (8 * i)) & 0xffu);
}

void put_float(char* out, double value) {
  const auto single = static_cast<float>(value);
  std::uint32_t bits;
  std::memcpy(&bits, &single, sizeof bits);
  put_u32(out, bits);
}

void put_vec3(char* out, const Vec3& v) {
  for (int i = 0; i < 3; ++i) put_float(out + 4 * i, v[static_cast<std::size_t>(i)]);
}

}  // namespace

void write_stl(std::ostream& out, const mesh::MeshData& mesh) {
  detail::check_writable(mesh, "STL");
  std::uint64_t triangles = 0;
  for (std::int32_t size : mesh.face_sizes) triangles += static_cast<std::uint64_t>(size - 2);
  if (triangles > std::numeric_limits<std::uint32_t>::max()) {
    throw Error(Status::invalid_mesh, "cannot write STL: " + std::to_string(triangles) +
                                          " triangles exceed the format's 32-bit count");
  }

  // Must not start with "solid", or readers may take the file for ASCII STL.
  char header[80] = {};
  const char title[] = "Linea binary STL";
  std::memcpy(header, title, sizeof title - 1);
  out.write(header, sizeof header);
  char count[4];
  put_u32(count, static_cast<std::uint32_t>(triangles));
  out.write(count, sizeof count);

  std::string buffer;
  char record[50] = {};  // normal, 3 vertices, 2-byte attribute (0)
  std::size_t offset = 0;
  for (std::int32_t size : mesh.face_sizes) {
    const Vec3 first = vertex(mesh, mesh.face_vertices[offset]);
    for (std::int32_t k = 1; k + 1 < size; ++k) {
      const Vec3 b = vertex(mesh, mesh.face_vertices[offset + static_cast<std::size_t>(k)]);
      const Vec3 c = vertex(mesh, mesh.face_vertices[offset + static_cast<std::size_t>(k) + 1]);
      put_vec3(record, facet_normal(first, b, c));
      put_vec3(record + 12, first);
      put_vec3(record + 24, b);
      put_vec3(record + 36, c);
      buffer.append(record, sizeof record);
    }
    offset += static_cast<std::size_t>(size);
    if (buffer.size() >= (1u << 16)) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

}  // namespace linea::io
