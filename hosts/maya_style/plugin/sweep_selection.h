// The lineaSweep selection: edges or vertices of one mesh (the directrices) and one NURBS curve (the section).
#pragma once

#include <linea/linea.h>

#include <vector>

#include "edge_paths.h"
#include "maya/MSelectionList.h"

namespace linea_maya {

struct SweepSelection {
  MDagPath mesh;
  MDagPath curve;
  std::vector<VertexPath> paths;  // one per connected piece of the selection: several make a pattern
  std::vector<double> section;    // the curve's CVs, 3 coordinates each
  linea_section_kind sectionKind = LINEA_SECTION_POLYLINE;
  bool sectionClosed = false;
};

// Reads the selection. Edges give the paths; with edges, a selected vertex
// marks where its path starts; vertices alone give the path the mesh edges
// between them form. Fails with a sentence starting with "selection:" or
// the item at fault, leaving @p out untouched.
MStatus read_sweep_selection(const MSelectionList& list, SweepSelection& out);

}  // namespace linea_maya
