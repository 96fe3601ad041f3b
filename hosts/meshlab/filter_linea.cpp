// The filters' names, parameters and the one applyFilter: layer to arrays, Linea insertion, edit back to the layer.
#include "filter_linea.h"

#include "layer_polygons.h"
#include "selection_path.h"
#include "sweep_parameters.h"

#include <linea/linea.h>

#include <vcg/complex/algorithms/update/bounding.h>
#include <vcg/complex/algorithms/update/normal.h>
#include <vcg/complex/algorithms/update/selection.h>
#include <vcg/complex/algorithms/update/topology.h>
#include <vcg/complex/allocate.h>

#include <memory>

using namespace linea_meshlab;

namespace {

// Progress to MeshLab's callback (the GUI's progress bar, meshlabserver's output).
void report(vcg::CallBackPos* progress, int percent, const char* what) {
  if (progress) progress(percent, what);
}

// Releases the handles of one application, whatever way it ends.
struct Handles {
  linea_surface surface = nullptr;
  linea_diagnostics diagnostics = nullptr;
  std::vector<linea_edit> edits;
  ~Handles() {
    for (linea_edit e : edits) linea_edit_release(e);
    linea_diagnostics_release(diagnostics);
    linea_surface_release(surface);
  }
};

// Normals, bounding box, selection counts and the adjacency MeshLab keeps, after the layer changed.
void refresh_layer(MeshModel& layer) {
  vcg::tri::Allocator<CMeshO>::CompactEveryVector(layer.cm);
  layer.cm.svn = int(vcg::tri::UpdateSelection<CMeshO>::VertexCount(layer.cm));
  layer.cm.sfn = int(vcg::tri::UpdateSelection<CMeshO>::FaceCount(layer.cm));
  if (layer.hasDataMask(MeshModel::MM_FACEFACETOPO)) vcg::tri::UpdateTopology<CMeshO>::FaceFace(layer.cm);
  if (layer.hasDataMask(MeshModel::MM_VERTFACETOPO)) vcg::tri::UpdateTopology<CMeshO>::VertexFace(layer.cm);
  vcg::tri::UpdateNormal<CMeshO>::PerVertexNormalizedPerFaceNormalized(layer.cm);
  vcg::tri::UpdateBounding<CMeshO>::Box(layer.cm);
}

// Adds a layer holding level `level` of the surface, named after the current
// layer, and makes it current; `description` says what it holds. False
// (nothing added) when Linea fails.
bool add_refined_layer(MeshDocument& document, linea_surface surface, int level, QString* description) {
  size_t vertex_count = 0, face_count = 0, face_vertex_count = 0;
  if (linea_surface_refine(surface, level) != LINEA_OK ||
      linea_surface_level_counts(surface, level, &vertex_count, &face_count, &face_vertex_count) != LINEA_OK)
    return false;
  std::vector<double> positions(3 * vertex_count);
  std::vector<int32_t> sizes(face_count), loops(face_vertex_count);
  if (linea_surface_level_positions(surface, level, positions.data(), vertex_count) != LINEA_OK ||
      linea_surface_level_faces(surface, level, sizes.data(), face_count, loops.data(), face_vertex_count) !=
          LINEA_OK)
    return false;
  const QString label = QString("%1 level %2").arg(document.mm()->label()).arg(level);
  MeshModel* refined = document.addNewMesh("", label, true);
  fill_layer(refined->cm, positions, sizes, loops);
  refresh_layer(*refined);
  *description = QString("'%1' (Catmull-Clark level %2: %3 vertices, %4 quads)")
                     .arg(label).arg(level).arg(vertex_count).arg(face_count);
  return true;
}

}  // namespace

FilterLineaPlugin::FilterLineaPlugin() {
  typeList << FP_LINEA_SWEEP << FP_LINEA_PATTERN;
  for (FilterIDType type : types()) actionList << new QAction(filterName(type), this);
}

QString FilterLineaPlugin::pluginName() const { return "FilterLinea"; }

QString FilterLineaPlugin::filterName(FilterIDType filter) const {
  switch (filter) {
    case FP_LINEA_SWEEP: return "Linea: Insert Sweep Feature";
    case FP_LINEA_PATTERN: return "Linea: Insert Sweep Pattern";
  }
  return "";
}

QString FilterLineaPlugin::filterInfo(FilterIDType filter) const {
  const QString common =
      "The current layer is read as a Catmull-Clark control mesh (polygons rebuilt from faux edges). "
      "The <b>directrix</b> is the path of mesh edges through the <b>selected vertices</b>: select exactly "
      "the vertices of one open path or one loop of edges. The <b>section</b> is the polyline held by the "
      "Section layer. The layer is edited in place: only the faces around the directrix change. "
      "Refused features change nothing and list every failed check.";
  switch (filter) {
    case FP_LINEA_SWEEP:
      return "Inserts a rib, groove, bump or cavity along the selected path with Linea. " + common;
    case FP_LINEA_PATTERN:
      return "Inserts Count copies of a feature: the first along the selected path, each next one moved by "
             "Step (or turned by Angle about the axis), projected back onto the layer and snapped onto its "
             "edges. All copies or none. " + common;
  }
  return "";
}

MeshFilterInterface::FilterClass FilterLineaPlugin::getClass(QAction*) {
  return FilterClass(MeshFilterInterface::Polygonal | MeshFilterInterface::Remeshing);
}

// FIXED: the filter reads a second layer, the section, named by a parameter.
MeshFilterInterface::FILTER_ARITY FilterLineaPlugin::filterArity(QAction*) const { return FIXED; }

int FilterLineaPlugin::getPreConditions(QAction*) const { return MeshModel::MM_FACENUMBER; }

int FilterLineaPlugin::postCondition(QAction*) const { return MeshModel::MM_GEOMETRY_AND_TOPOLOGY_CHANGE; }

void FilterLineaPlugin::initParameterSet(QAction* action, MeshDocument& document, RichParameterList& list) {
  add_sweep_parameters(document, &list);
  if (ID(action) == FP_LINEA_PATTERN) add_pattern_parameters(&list);
}

bool FilterLineaPlugin::fail(const QString& headline, const QStringList& lines) {
  // MeshLab's window shows the message as rich text after its own headline: one line per problem.
  errorMessage = headline.toHtmlEscaped();
  Log(GLLogStream::WARNING, qUtf8Printable("Linea: " + headline));
  for (const QString& line : lines) {
    errorMessage += "<br>" + line.toHtmlEscaped();
    Log(GLLogStream::WARNING, qUtf8Printable("Linea: " + line));
  }
  return false;
}

bool FilterLineaPlugin::applyFilter(QAction* action, MeshDocument& document, const RichParameterList& list,
                                    vcg::CallBackPos* progress) {
  errorMessage.clear();
  const bool pattern = ID(action) == FP_LINEA_PATTERN;
  MeshModel* layer = document.mm();
  report(progress, 0, "Linea: reading the selection and the section");

  QStringList problems;
  SweepRequest request;
  read_sweep_parameters(list, &request, &problems);
  const QString feature = class_word(request.params.feature_class);
  int count = 1;
  const linea_pattern_transform transform = pattern ? read_pattern_parameters(list, &count) : linea_pattern_transform{};

  std::vector<double> section;
  bool section_closed = false;
  if (!request.section_layer || request.section_layer == layer) {
    problems << "Section: the section must be another layer than the current one, which the feature goes into";
  } else {
    section_from_layer(request.section_layer->cm, &section, &section_closed, &problems);
  }
  LayerPolygons polygons;
  QString mesh_problem;
  Path directrix;
  if (!read_layer_polygons(layer->cm, &polygons, &mesh_problem)) {
    problems << mesh_problem;
  } else {
    directrix_from_selection(layer->cm, polygons, request.reverse, &directrix, &problems);
  }
  if (!problems.isEmpty())
    return fail(QString("the %1 was not inserted; layer '%2' is unchanged:").arg(feature).arg(layer->label()),
                problems);

  report(progress, 20, "Linea: building the control mesh");
  Handles handles;
  if (linea_surface_create(nullptr, polygons.positions.data(), polygons.positions.size() / 3,
                           polygons.face_sizes.data(), polygons.face_sizes.size(), polygons.face_vertices.data(),
                           polygons.face_vertices.size(), &handles.surface) != LINEA_OK) {
    return fail(QString("layer '%1' is not a mesh Linea can work on; it is unchanged:").arg(layer->label()),
                {linea_last_error_message()});
  }

  linea_sweep_params& p = request.params;
  if (p.insertion_level > 0) {
    // The selection is on the layer (the control mesh); a level-k insertion
    // takes the same path along the edges of level k.
    report(progress, 30, "Linea: mapping the selected path to the insertion level");
    size_t mapped_count = 0;
    std::vector<int32_t> mapped;
    const int32_t* path = directrix.vertices.data();
    const size_t path_count = directrix.vertices.size();
    const int32_t closed = directrix.closed ? 1 : 0;
    linea_status mapped_status = linea_surface_refine(handles.surface, p.insertion_level);
    if (mapped_status == LINEA_OK)
      mapped_status = linea_surface_level_path(handles.surface, p.insertion_level, path, path_count, closed,
                                               nullptr, 0, &mapped_count);
    if (mapped_status == LINEA_OK) {
      mapped.resize(mapped_count);
      mapped_status = linea_surface_level_path(handles.surface, p.insertion_level, path, path_count, closed,
                                               mapped.data(), mapped.size(), &mapped_count);
    }
    if (mapped_status != LINEA_OK)
      return fail(QString("the %1 was not inserted; layer '%2' is unchanged:").arg(feature).arg(layer->label()),
                  {QString("InsertionLevel: %1").arg(linea_last_error_message())});
    directrix.vertices = mapped;
  }

  report(progress, 40, pattern ? "Linea: inserting the pattern" : "Linea: inserting the feature");
  p.section_points = section.data();
  p.section_point_count = section.size() / 3;
  p.section_closed = section_closed ? 1 : 0;
  p.directrix = directrix.vertices.data();
  p.directrix_count = directrix.vertices.size();
  p.directrix_closed = directrix.closed ? 1 : 0;
  handles.edits.assign(count > 0 ? size_t(count) : 1, nullptr);
  const linea_status status =
      pattern ? linea_surface_insert_sweep_generated_pattern(handles.surface, &p, count, &transform,
                                                              handles.edits.data(), &handles.diagnostics)
              : linea_surface_insert_sweep(handles.surface, &p, handles.edits.data(), &handles.diagnostics);
  if (status != LINEA_OK) {
    QStringList lines = diagnostic_lines(handles.diagnostics);
    if (lines.isEmpty()) lines << QString("%1: %2").arg(linea_status_name(status)).arg(linea_last_error_message());
    return fail(QString("the %1 was not inserted (%2 %3); layer '%4' is unchanged:")
                    .arg(pattern ? feature + " pattern" : feature)
                    .arg(lines.size()).arg(lines.size() == 1 ? "problem" : "problems").arg(layer->label()),
                lines);
  }

  report(progress, 60, "Linea: applying the topology edit to the layer");
  QString edit_problem;
  for (linea_edit edit : handles.edits) {
    if (!edit) continue;
    if (!apply_edit(layer->cm, &polygons, edit, &edit_problem)) {
      refresh_layer(*layer);
      return fail("applying Linea's topology edit failed (a bug in Linea or this plug-in; please report it):",
                  {edit_problem});
    }
  }
  refresh_layer(*layer);
  linea_edit_summary first{}, last{};
  first.struct_size = last.struct_size = sizeof(linea_edit_summary);
  linea_edit_get_summary(handles.edits.front(), &first);
  linea_edit_get_summary(handles.edits.back(), &last);
  Log("Linea: inserted %s into '%s': %d -> %d vertices, %d -> %d polygons",
      qUtf8Printable(pattern ? QString("%1 %2").arg(count).arg(class_word(request.params.feature_class, true))
                             : "a " + feature),
      qUtf8Printable(layer->label()), int(first.vertices_before), int(last.vertices_after),
      int(first.faces_before), int(last.faces_after));

  if (request.refine_levels > 0) {
    report(progress, 80, "Linea: refining the result");
    QString refined;
    if (!add_refined_layer(document, handles.surface, request.refine_levels, &refined)) {
      return fail(QString("the %1 is in layer '%2', but refining it failed:").arg(feature).arg(layer->label()),
                  {linea_last_error_message()});
    }
    Log("Linea: added layer %s", qUtf8Printable(refined));
  }
  report(progress, 100, "Linea: done");
  return true;
}

MESHLAB_PLUGIN_NAME_EXPORTER(FilterLineaPlugin)
