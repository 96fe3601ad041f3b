// Normalising directrix paths and reading their positions off the control mesh.
#include "core/sweep/directrix_path.h"

#include <string>

#include "core/error.h"

namespace linea::sweep {

DirectrixPath normalise_directrix(const DirectrixParams& directrix) {
  DirectrixPath path{directrix.vertices, directrix.closed};
  if (path.vertices.size() >= 2 && path.vertices.front() == path.vertices.back()) {
    path.vertices.pop_back();
    path.closed = true;
  }
  return path;
}

curves::Polyline directrix_polyline(const DirectrixPath& path, const mesh::ControlMesh& mesh) {
  curves::Polyline polyline;
  polyline.closed = path.closed;
  polyline.points.reserve(path.vertices.size());
  for (std::size_t i = 0; i < path.vertices.size(); ++i) {
    const int32_t v = path.vertices[i];
    if (v < 0 || static_cast<std::size_t>(v) >= mesh.vertex_count()) {
      throw Error(Status::out_of_range, "directrix[" + std::to_string(i) + "]: vertex " +
                                            std::to_string(v) + " is not a vertex of the mesh");
    }
    polyline.points.push_back(mesh.position(v));
  }
  return polyline;
}

curves::Polyline directrix_curve_polyline(const DirectrixParams& directrix) {
  curves::Polyline polyline{directrix.curve, directrix.closed};
  if (polyline.points.size() >= 2 && polyline.points.front() == polyline.points.back()) {
    polyline.points.pop_back();
    polyline.closed = true;
  }
  return polyline;
}

curves::Polyline directrix_polyline(const FeatureParams& params, const mesh::ControlMesh& mesh) {
  if (sweeps_region(params.feature_class)) return directrix_curve_polyline(params.directrix);
  return directrix_polyline(normalise_directrix(params.directrix), mesh);
}

}  // namespace linea::sweep
