// C entry points for linea_surface: creation, files, creases, refinement, limit evaluation.
#include <linea/linea.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <memory>

#include "capi/handles.h"
#include "core/io/mesh_io.h"

using linea::Error;
using linea::Status;
using linea::capi::guarded;
using linea::capi::require;
using linea::capi::require_capacity;
using linea::capi::surface_of;
namespace mesh = linea::mesh;
namespace subdiv = linea::subdiv;

namespace {

subdiv::SurfaceOptions to_core_options(const linea_surface_options* options) {
  subdiv::SurfaceOptions core;
  if (options == nullptr) return core;
  if (options->struct_size < sizeof(linea_surface_options) ||
      options->struct_size > (std::size_t{1} << 16)) {
    throw Error(Status::invalid_argument,
                "options.struct_size: set it with linea_surface_options_init()");
  }
  switch (linea::capi::enum_value(options->scheme)) {
    case LINEA_SCHEME_CATMULL_CLARK: core.scheme = mesh::Scheme::catmull_clark; break;
    case LINEA_SCHEME_LOOP: core.scheme = mesh::Scheme::loop; break;
    case LINEA_SCHEME_BILINEAR: core.scheme = mesh::Scheme::bilinear; break;
    default:
      throw Error(Status::invalid_argument, "options.scheme: " +
                                                std::to_string(linea::capi::enum_value(options->scheme)) +
                                                " is not a linea_scheme");
  }
  switch (linea::capi::enum_value(options->boundary)) {
    case LINEA_BOUNDARY_EDGE_AND_CORNER:
      core.boundary = mesh::BoundaryInterpolation::edge_and_corner;
      break;
    case LINEA_BOUNDARY_EDGE_ONLY: core.boundary = mesh::BoundaryInterpolation::edge_only; break;
    case LINEA_BOUNDARY_NONE: core.boundary = mesh::BoundaryInterpolation::none; break;
    default:
      throw Error(Status::invalid_argument,
                  "options.boundary: " + std::to_string(linea::capi::enum_value(options->boundary)) +
                      " is not a linea_boundary");
  }
  return core;
}

// Counts beyond what int32_t indices can address are refused before any allocation.
void require_count(std::size_t count, const char* parameter) {
  if (count > static_cast<std::size_t>(std::numeric_limits<int32_t>::max())) {
    throw Error(Status::invalid_argument,
                std::string(parameter) + ": " + std::to_string(count) + " is too large");
  }
}

void publish(std::unique_ptr<linea_surface_t> surface, linea_surface* out) {
  linea::capi::publish(std::move(surface), linea::capi::HandleKind::surface, out);
}

void require_finite(double value, const char* parameter) {
  if (!std::isfinite(value))
    throw Error(Status::invalid_argument, std::string(parameter) + ": must be a finite number");
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_surface_options_init(linea_surface_options* options) {
  return guarded([&] {
    require(options, "options");
    std::memset(options, 0, sizeof(*options));
    options->struct_size = sizeof(*options);
    options->scheme = LINEA_SCHEME_CATMULL_CLARK;
    options->boundary = LINEA_BOUNDARY_EDGE_AND_CORNER;
  });
}

LINEA_API linea_status linea_surface_create(const linea_surface_options* options,
                                            const double* positions, size_t vertex_count,
                                            const int32_t* face_sizes, size_t face_count,
                                            const int32_t* face_vertices,
                                            size_t face_vertex_count, linea_surface* out) {
  return guarded([&] {
    require(out, "out");
    const subdiv::SurfaceOptions core_options = to_core_options(options);
    if (vertex_count == 0)
      throw Error(Status::invalid_argument, "vertex_count: the mesh has no vertices");
    if (face_count == 0) throw Error(Status::invalid_argument, "face_count: the mesh has no faces");
    require_count(vertex_count, "vertex_count");
    require_count(face_count, "face_count");
    require_count(face_vertex_count, "face_vertex_count");
    require(positions, "positions");
    require(face_sizes, "face_sizes");
    require(face_vertices, "face_vertices");
    mesh::MeshData data;
    data.positions.assign(positions, positions + 3 * vertex_count);
    data.face_sizes.assign(face_sizes, face_sizes + face_count);
    data.face_vertices.assign(face_vertices, face_vertices + face_vertex_count);
    publish(std::unique_ptr<linea_surface_t>(new linea_surface_t{subdiv::Surface(data, core_options)}),
            out);
  });
}

LINEA_API linea_status linea_surface_create_from_file(const char* path,
                                                      const linea_surface_options* options,
                                                      linea_surface* out) {
  return guarded([&] {
    require(path, "path");
    require(out, "out");
    const subdiv::SurfaceOptions core_options = to_core_options(options);
    const mesh::MeshData data = linea::io::read_mesh(path);
    try {
      publish(std::unique_ptr<linea_surface_t>(new linea_surface_t{subdiv::Surface(data, core_options)}),
              out);
    } catch (const Error& error) {
      // Name the file as well as the element, so a batch run says which input was bad.
      throw Error(error.status(), std::string(path) + ": " + error.what());
    }
  });
}

LINEA_API linea_status linea_surface_clone(linea_surface surface, linea_surface* out) {
  return guarded([&] {
    const auto& source = surface_of(surface);
    require(out, "out");
    publish(std::unique_ptr<linea_surface_t>(new linea_surface_t{subdiv::Surface(source.surface), source.model, {}}),
            out);
  });
}

LINEA_API void linea_surface_release(linea_surface surface) {
  if (surface == nullptr) return;
  guarded([&] {
    surface_of(surface);
    linea::capi::unregister_handle(surface);
    delete surface;
  });
}

LINEA_API linea_status linea_surface_write_file(linea_surface surface, const char* path,
                                                int32_t level) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require(path, "path");
    linea::io::format_from_path(path);  // an unknown extension fails before any work
    linea::io::write_mesh(path, s.level_mesh_data(level));
  });
}

LINEA_API linea_status linea_surface_get_options(linea_surface surface,
                                                 linea_surface_options* options) {
  return guarded([&] {
    const auto& core = surface_of(surface).surface.options();
    require(options, "options");
    linea_surface_options result;
    std::memset(&result, 0, sizeof(result));
    result.struct_size = sizeof(result);
    result.scheme = core.scheme == mesh::Scheme::loop       ? LINEA_SCHEME_LOOP
                    : core.scheme == mesh::Scheme::bilinear ? LINEA_SCHEME_BILINEAR
                                                            : LINEA_SCHEME_CATMULL_CLARK;
    result.boundary = core.boundary == mesh::BoundaryInterpolation::none ? LINEA_BOUNDARY_NONE
                      : core.boundary == mesh::BoundaryInterpolation::edge_only
                          ? LINEA_BOUNDARY_EDGE_ONLY
                          : LINEA_BOUNDARY_EDGE_AND_CORNER;
    *options = result;
  });
}

LINEA_API linea_status linea_surface_get_info(linea_surface surface, linea_surface_info* info) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require(info, "info");
    if (info->struct_size < offsetof(linea_surface_info, refined_level) + sizeof(int32_t) ||
        info->struct_size > (std::size_t{1} << 16))
      throw Error(Status::invalid_argument,
                  "info.struct_size: set it to sizeof(linea_surface_info) before the call");
    const mesh::TopologySummary t = s.control_mesh().summary(s.options().scheme);
    linea_surface_info result;
    std::memset(&result, 0, sizeof(result));
    result.struct_size = sizeof(result);
    result.vertex_count = t.vertices;
    result.face_count = t.faces;
    result.edge_count = t.edges;
    result.boundary_edge_count = t.boundary_edges;
    result.boundary_loop_count = t.boundary_loops;
    result.component_count = t.components;
    result.euler_characteristic = t.euler_characteristic;
    result.genus = t.genus;
    result.crease_edge_count = t.crease_edges;
    result.corner_vertex_count = t.corner_vertices;
    result.extraordinary_vertex_count = t.extraordinary_vertices;
    result.non_quad_face_count = t.non_quad_faces;
    result.refined_level = s.refined_level();
    linea::capi::copy_out(info, result);
  });
}

LINEA_API linea_status linea_surface_set_edge_sharpness(linea_surface surface, int32_t v0,
                                                        int32_t v1, double sharpness) {
  return guarded([&] {
    auto& handle = surface_of(surface);
    require_finite(sharpness, "sharpness");
    handle.model.set_edge_crease(handle.surface, v0, v1, sharpness);  // recorded in the history
  });
}

LINEA_API linea_status linea_surface_get_edge_sharpness(linea_surface surface, int32_t v0,
                                                        int32_t v1, double* sharpness) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require(sharpness, "sharpness");
    *sharpness = s.edge_sharpness(v0, v1);
  });
}

LINEA_API linea_status linea_surface_set_vertex_sharpness(linea_surface surface, int32_t v,
                                                          double sharpness) {
  return guarded([&] {
    auto& handle = surface_of(surface);
    require_finite(sharpness, "sharpness");
    handle.model.set_vertex_crease(handle.surface, v, sharpness);  // recorded in the history
  });
}

LINEA_API linea_status linea_surface_get_vertex_sharpness(linea_surface surface, int32_t v,
                                                          double* sharpness) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require(sharpness, "sharpness");
    *sharpness = s.vertex_sharpness(v);
  });
}

LINEA_API linea_status linea_surface_level_crease_count(linea_surface surface, int32_t level,
                                                        size_t* count) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require(count, "count");
    std::vector<mesh::CreaseEdge> creases;
    s.level_creases(level, creases);
    *count = creases.size();
  });
}

LINEA_API linea_status linea_surface_level_creases(linea_surface surface, int32_t level,
                                                   int32_t* edge_vertices, double* sharpness,
                                                   size_t capacity) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    std::vector<mesh::CreaseEdge> creases;
    s.level_creases(level, creases);
    // An empty list needs no buffers: hosts copy "count then copy" without a special case.
    if (!creases.empty() || capacity > 0) {
      require(edge_vertices, "edge_vertices");
      require(sharpness, "sharpness");
    }
    require_capacity(capacity, creases.size(), "capacity", "edges");
    for (std::size_t i = 0; i < creases.size(); ++i) {
      edge_vertices[2 * i] = creases[i].v0;
      edge_vertices[2 * i + 1] = creases[i].v1;
      sharpness[i] = creases[i].sharpness;
    }
  });
}

LINEA_API linea_status linea_surface_refine(linea_surface surface, int32_t level) {
  return guarded([&] { surface_of(surface).surface.refine(level); });
}

LINEA_API linea_status linea_surface_level_counts(linea_surface surface, int32_t level,
                                                  size_t* vertex_count, size_t* face_count,
                                                  size_t* face_vertex_count) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    if (!vertex_count && !face_count && !face_vertex_count)
      throw Error(Status::invalid_argument,
                  "vertex_count, face_count, face_vertex_count: all are NULL; pass at least one");
    const std::size_t vertices = s.level_vertex_count(level);
    const std::size_t faces = s.level_face_count(level);
    const std::size_t face_vertices = s.level_face_vertex_count(level);
    if (vertex_count) *vertex_count = vertices;
    if (face_count) *face_count = faces;
    if (face_vertex_count) *face_vertex_count = face_vertices;
  });
}

LINEA_API linea_status linea_surface_level_positions(linea_surface surface, int32_t level,
                                                     double* positions, size_t capacity) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    const std::size_t needed = s.level_vertex_count(level);
    require(positions, "positions");
    require_capacity(capacity, needed, "capacity", "vertices");
    s.level_positions(level, positions);
  });
}

LINEA_API linea_status linea_surface_level_faces(linea_surface surface, int32_t level,
                                                 int32_t* face_sizes, size_t face_capacity,
                                                 int32_t* face_vertices,
                                                 size_t face_vertex_capacity) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    const std::size_t faces = s.level_face_count(level);
    const std::size_t corners = s.level_face_vertex_count(level);
    require(face_sizes, "face_sizes");
    require(face_vertices, "face_vertices");
    require_capacity(face_capacity, faces, "face_capacity", "faces");
    require_capacity(face_vertex_capacity, corners, "face_vertex_capacity", "indices");
    s.level_faces(level, face_sizes, face_vertices);
  });
}

LINEA_API linea_status linea_surface_level_path(linea_surface surface, int32_t level,
                                                const int32_t* path, size_t path_count,
                                                int32_t closed, int32_t* level_path,
                                                size_t capacity, size_t* level_path_count) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    if (path_count > 0) require(path, "path");
    require_count(path_count, "path_count");
    require(level_path_count, "level_path_count");
    if (!level_path && capacity > 0)
      throw Error(Status::invalid_argument, "level_path: must not be NULL when capacity is " +
                                                std::to_string(capacity));
    const std::vector<int32_t> control_path(path, path + path_count);
    const std::vector<int32_t> mapped = s.level_path(level, control_path, closed != 0);
    // The first call of two asks for the count only.
    if (level_path) {
      require_capacity(capacity, mapped.size(), "capacity", "vertices");
      std::copy(mapped.begin(), mapped.end(), level_path);
    }
    *level_path_count = mapped.size();
  });
}

LINEA_API linea_status linea_surface_limit_evaluate(linea_surface surface, int32_t face,
                                                    double u, double v, double* position,
                                                    double* du, double* dv, double* normal) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require(position, "position");
    const subdiv::LimitSample sample = s.evaluate_limit(face, u, v);
    std::copy(sample.position.begin(), sample.position.end(), position);
    if (du) std::copy(sample.du.begin(), sample.du.end(), du);
    if (dv) std::copy(sample.dv.begin(), sample.dv.end(), dv);
    if (normal) std::copy(sample.normal.begin(), sample.normal.end(), normal);
  });
}

LINEA_API linea_status linea_surface_limit_points(linea_surface surface, int32_t level,
                                                  double* positions, double* normals,
                                                  size_t capacity) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    const std::size_t needed = s.level_vertex_count(level);
    require(positions, "positions");
    require_capacity(capacity, needed, "capacity", "vertices");
    // Computed into scratch space first so that a failure writes nothing.
    std::vector<double> p(3 * needed), n(normals ? 3 * needed : 0);
    s.limit_points(level, p.data(), normals ? n.data() : nullptr);
    std::copy(p.begin(), p.end(), positions);
    if (normals) std::copy(n.begin(), n.end(), normals);
  });
}

}  // extern "C"
