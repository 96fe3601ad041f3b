// One step of a surface's feature history: what the user defined, and what applying it gave.
#pragma once

#include <cstdint>
#include <vector>

#include <memory>

#include "core/bspline_model/charline_params.h"
#include "core/charline/report.h"
#include "core/mesh/control_mesh.h"
#include "core/model/local_patch.h"
#include "core/model/vertex_ids.h"
#include "core/sweep/diagnostic.h"
#include "core/sweep/feature_params.h"

namespace linea::model {

struct CharlineRecord;  // charline_record.h

// The numeric values are those of the C enum linea_history_kind.
enum class EntryKind : int { sweep = 0, vertex_move = 1, crease = 2, character_line = 3 };

// The numeric values are those of the C enum linea_feature_state.
enum class EntryState : int {
  active = 0,      // applied
  suppressed = 1,  // switched off by the user; kept in the history
  failed = 2,      // does not fit the surface any more; skipped, with diagnostics
};

// The defining data of an entry: everything a model file stores. Host
// selections are kept as persistent vertex ids, so that an earlier edit that
// renumbers the control mesh does not move them.
struct Entry {
  int32_t id = 0;  // stable and unique in its model; owner of the vertices it adds
  EntryKind kind = EntryKind::sweep;
  bool suppressed = false;
  // sweep: every parameter except directrix.vertices (kept in `vertices`).
  sweep::FeatureParams params;
  // sweep: the directrix path; vertex_move: the vertex; crease: the edge's
  // two vertices, or one vertex for a corner.
  std::vector<VertexId> vertices;
  mesh::Point3 position{};  // vertex_move: where the vertex goes
  double sharpness = 0.0;   // crease: the sharpness set
  // character_line: the line as the user gave it (targets, limiting lines,
  // options), solved again on the surface as it stands whenever it is applied.
  bspline_model::CharlineParams charline;
};

// What applying an entry gave on the surface as it stood before it.
struct Applied {
  EntryState state = EntryState::active;
  std::vector<sweep::Diagnostic> diagnostics;  // why it failed (empty otherwise)
  mesh::TopologyEdit edit;                     // what it changed in the control mesh
  std::vector<int32_t> vertices;               // `vertices` as indices before it (-1: gone)
  std::shared_ptr<const LocalPatch> patch;     // a sweep along a vertex path: what it read
  charline::FeatureReport report;              // a character line: how close the surface came
  // A character line: what its solve read and gave, so that a regeneration
  // that leaves all of that as it was re-applies the result instead of
  // solving again; `reused` says whether this application did.
  std::shared_ptr<const CharlineRecord> charline_record;
  bool reused = false;
  // What undoing the entry in place needs while it is the last one
  // (FeatureModel::undo), in O(size of the entry). A sweep made by a region
  // edit of its own: what the edit replaced, and the ids its removed
  // vertices had. A control-point move or a character line: the positions
  // its moved vertices (edit.added_vertices) had before it.
  std::shared_ptr<const mesh::RegionRestore> restore;
  std::vector<VertexId> removed_ids;
  std::vector<mesh::Point3> moved_from;
};

}  // namespace linea::model
