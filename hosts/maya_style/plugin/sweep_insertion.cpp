// lineaSweep through the C ABI: surface from the host mesh, sweep parameters, insertion or pattern, edits.
#include "sweep_insertion.h"

#include "diagnostics_text.h"
#include "linea_handles.h"
#include "maya/MFnMesh.h"

namespace linea_maya {
namespace {

const char* class_word(linea_feature_class c) {
  static const char* const words[] = {"rib", "groove", "bump", "cavity", "boss", "pocket"};
  return words[static_cast<int>(c)];
}

// A transient copy of the host mesh for Linea (the command keeps no surface).
MStatus surface_from_mesh(const MDagPath& path, SurfaceHandle& out, std::vector<std::string>& errors) {
  MFnMesh mesh(path);
  MPointArray points;
  mesh.getPoints(points);
  std::vector<double> positions;
  for (const MPoint& p : points) positions.insert(positions.end(), {p.x, p.y, p.z});
  std::vector<int32_t> sizes, loops;
  for (int f = 0; f < mesh.numPolygons(); ++f) {
    MIntArray loop;
    mesh.getPolygonVertices(f, loop);
    sizes.push_back(static_cast<int32_t>(loop.size()));
    loops.insert(loops.end(), loop.begin(), loop.end());
  }
  linea_surface surface = nullptr;
  if (linea_surface_create(nullptr, positions.data(), points.size(), sizes.data(), sizes.size(), loops.data(),
                           loops.size(), &surface) != LINEA_OK) {
    errors.push_back(path.partialPathName() + ": Linea cannot use this mesh: " + linea_last_error_message());
    return MS::kFailure;
  }
  out.reset(surface);
  const MStatus passed = pass_creases_to_linea(surface, host_creases(mesh));
  if (!passed) errors.push_back(path.partialPathName() + ": " + passed.errorString());
  return passed;
}

linea_sweep_params sweep_params(const SweepRequest& r, const SweepSelection& s) {
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.feature_class = r.featureClass;
  p.section_points = s.section.data();
  p.section_point_count = s.section.size() / 3;
  p.section_kind = s.sectionKind;
  p.section_closed = s.sectionClosed ? 1 : 0;
  p.behaviour = r.behaviour;
  p.k = r.k;
  p.k0 = r.k0;
  p.k1 = r.k1;
  p.portions = r.portions.empty() ? nullptr : r.portions.data();
  p.portion_count = r.portions.size();
  p.alpha = r.alpha;
  p.scale_width = r.scaleWidth ? 1 : 0;
  p.scale_height = r.scaleHeight ? 1 : 0;
  p.insertion_level = r.level;
  p.crease_sharpness = r.crease;
  return p;
}

// A level-K insertion takes its directrix in level-K vertex numbers, and the
// selection is on the host's mesh (Linea's control mesh): Linea refines to K
// and carries each selected path along the same edges to that level.
MStatus paths_at_level(linea_surface surface, int level, const std::vector<VertexPath>& selected,
                       std::vector<VertexPath>& out, std::vector<std::string>& errors) {
  if (linea_surface_refine(surface, level) != LINEA_OK) {
    errors.push_back(std::string("-l/-level: ") + linea_last_error_message());
    return MS::kFailure;
  }
  std::vector<VertexPath> mapped;
  for (const VertexPath& path : selected) {
    const int32_t closed = path.closed ? 1 : 0;
    size_t count = 0;
    VertexPath at_level;
    at_level.closed = path.closed;
    linea_status status = linea_surface_level_path(surface, level, path.vertices.data(), path.vertices.size(),
                                                   closed, nullptr, 0, &count);
    if (status == LINEA_OK) {
      at_level.vertices.resize(count);
      status = linea_surface_level_path(surface, level, path.vertices.data(), path.vertices.size(), closed,
                                        at_level.vertices.data(), count, &count);
    }
    if (status != LINEA_OK) {
      errors.push_back(std::string("the selected path at level ") + std::to_string(level) + ": " +
                       linea_last_error_message());
      return MS::kFailure;
    }
    mapped.push_back(std::move(at_level));
  }
  out = std::move(mapped);
  return MS::kSuccess;
}

}  // namespace

MStatus insert_with_linea(const SweepRequest& request, const SweepSelection& selection,
                          std::vector<MeshEdit>& edits, CreaseTable& creasesAfter,
                          std::vector<std::string>& errors) {
  SurfaceHandle surface;
  if (!surface_from_mesh(selection.mesh, surface, errors)) return MS::kFailure;
  std::vector<VertexPath> paths = selection.paths;
  if (request.level > 0 && !paths_at_level(surface.get(), request.level, selection.paths, paths, errors))
    return MS::kFailure;
  linea_sweep_params params = sweep_params(request, selection);
  const VertexPath& first = paths.front();
  params.directrix = first.vertices.data();
  params.directrix_count = first.vertices.size();
  params.directrix_closed = first.closed ? 1 : 0;

  const std::size_t members = request.generatedPattern ? static_cast<std::size_t>(request.patternCount)
                                                       : paths.size();
  std::vector<linea_edit> raw(members, nullptr);
  linea_diagnostics rawDiagnostics = nullptr;
  linea_status status;
  if (request.generatedPattern) {
    status = linea_surface_insert_sweep_generated_pattern(surface.get(), &params, request.patternCount,
                                                          &request.transform, raw.data(), &rawDiagnostics);
  } else if (members == 1) {
    status = linea_surface_insert_sweep(surface.get(), &params, raw.data(), &rawDiagnostics);
  } else {
    std::vector<int32_t> directrices;
    std::vector<size_t> counts;
    std::vector<int32_t> closed;
    for (const VertexPath& path : paths) {
      directrices.insert(directrices.end(), path.vertices.begin(), path.vertices.end());
      counts.push_back(path.vertices.size());
      closed.push_back(path.closed ? 1 : 0);
    }
    status = linea_surface_insert_sweep_pattern(surface.get(), &params, directrices.data(), counts.data(),
                                                closed.data(), members, raw.data(), &rawDiagnostics);
  }
  std::vector<EditHandle> owned;
  for (linea_edit e : raw) owned.emplace_back(e);
  DiagnosticsHandle diagnostics(rawDiagnostics);
  if (status != LINEA_OK) {
    const std::string what = std::string("the ") + class_word(request.featureClass) +
                             (members > 1 ? " pattern" : "") + " was not inserted";
    std::vector<std::string> lines;
    if (diagnostics) lines = diagnostic_lines(diagnostics.get(), selection.curve.partialPathName());
    if (lines.empty()) lines.push_back(linea_last_error_message());
    errors.push_back(what + " (" + std::to_string(lines.size()) + (lines.size() == 1 ? " problem" : " problems") + "):");
    errors.insert(errors.end(), lines.begin(), lines.end());
    return MS::kFailure;
  }
  std::vector<MeshEdit> read(members);
  for (std::size_t m = 0; m < members; ++m) {
    MStatus ok = read_mesh_edit(owned[m].get(), read[m]);
    if (!ok) {
      errors.push_back(ok.errorString());
      return MS::kFailure;
    }
  }
  CreaseTable creases;
  MStatus ok = linea_creases(surface.get(), creases);
  if (!ok) {
    errors.push_back(ok.errorString());
    return MS::kFailure;
  }
  edits = std::move(read);
  creasesAfter = std::move(creases);
  return MS::kSuccess;
}

}  // namespace linea_maya
