// Applying one history entry to a surface: resolving its vertex ids, building it, or failing it cleanly.
#include "core/model/replay.h"

#include <string>

#include "core/error.h"
#include "core/error_text.h"
#include "core/model/charline_entry.h"
#include "core/model/charline_record.h"
#include "core/model/level_directrix.h"
#include "core/model/vertex_move.h"

namespace linea::model {
namespace {

const char* selection_name(EntryKind kind) {
  switch (kind) {
    case EntryKind::sweep:
      return "directrix";
    case EntryKind::vertex_move:
      return "vertex";
    case EntryKind::crease:
      return "crease";
    case EntryKind::character_line:
      return "character_line";  // names no vertex: its lines are in space
  }
  return "vertices";
}

// The entry's vertices as current indices; a diagnostic for each one gone.
std::vector<int32_t> resolve(const Entry& entry, const VertexIds& ids, std::vector<sweep::Diagnostic>& missing) {
  std::vector<int32_t> indices;
  for (std::size_t k = 0; k < entry.vertices.size(); ++k) {
    const int32_t index = ids.index(entry.vertices[k]);
    if (index < 0)
      missing.push_back({sweep::DiagnosticCode::feature_not_buildable,
                         std::string(selection_name(entry.kind)) + "[" + std::to_string(k) + "]",
                         "the " + describe(entry.vertices[k]) +
                             " it was given on no longer exists (an earlier feature replaced it)"});
    indices.push_back(index);
  }
  return indices;
}

// A core error as a diagnostic: "parameter: sentence" split at the first colon.
sweep::Diagnostic as_diagnostic(const Error& error) {
  const std::string text = error.what();
  return {sweep::DiagnosticCode::feature_not_buildable, message_parameter(text, "entry"), message_sentence(text)};
}

}  // namespace

sweep::FeatureParams resolved_params(const Entry& entry, const std::vector<int32_t>& directrix) {
  sweep::FeatureParams params = entry.params;
  params.directrix.vertices = directrix;
  return params;
}

Applied apply_entry(subdiv::Surface& surface, const VertexIds& ids, const Entry& entry,
                    const CharlineRecord* previous) {
  Applied applied;
  applied.vertices = resolve(entry, ids, applied.diagnostics);
  if (entry.suppressed) {
    applied.state = EntryState::suppressed;
    applied.diagnostics.clear();
    return applied;
  }
  if (!applied.diagnostics.empty()) {
    applied.state = EntryState::failed;
    return applied;
  }
  try {
    switch (entry.kind) {
      case EntryKind::sweep: {
        if (!applied.vertices.empty()) applied.patch = capture_patch(surface, ids, applied.vertices);
        // A path at a refined level is kept as the control-mesh path it refines from.
        const bool refined_path = entry.params.insertion_level >= 1 && !applied.vertices.empty();
        const std::vector<int32_t> directrix =
            refined_path ? level_path_of_control_path(surface, entry.params.insertion_level, applied.vertices,
                                                      entry.params.directrix.closed)
                         : applied.vertices;
        sweep::PreparedInsertion prepared = sweep::prepare_insertion(surface, resolved_params(entry, directrix));
        if (!prepared.result.diagnostics.empty()) {
          applied.state = EntryState::failed;
          applied.diagnostics = std::move(prepared.result.diagnostics);
          return applied;
        }
        // The prepared report is the one the commit gives.
        for (int32_t v : prepared.result.edit.removed_vertices) applied.removed_ids.push_back(ids.id(v));
        sweep::commit_insertion(surface, prepared);  // throws only before the surface changes
        applied.edit = std::move(prepared.result.edit);
        applied.restore = std::move(prepared.result.restore);
        break;
      }
      case EntryKind::vertex_move:
        applied.moved_from = {surface.control_mesh().position(applied.vertices.at(0))};
        applied.edit = move_control_vertex(surface, applied.vertices.at(0), entry.position);
        break;
      case EntryKind::crease:
        if (applied.vertices.size() == 1)
          surface.set_vertex_sharpness(applied.vertices[0], entry.sharpness);
        else
          surface.set_edge_sharpness(applied.vertices.at(0), applied.vertices.at(1), entry.sharpness);
        break;
      case EntryKind::character_line: {
        // Solved again on the surface as it now stands, unless an earlier
        // edit left everything the last solve read as it was.
        std::shared_ptr<const CharlineRecord> record;
        if (previous && previous->params == entry.charline) {
          mesh::MeshData now = surface.control_mesh().to_mesh_data();
          if (charline_reusable(*previous, now, surface.options())) {
            record = reapplied_record(*previous, std::move(now), ids);
            applied.reused = true;
          }
        }
        if (!record) record = solve_and_record(surface, ids, entry.charline);
        applied.edit = moved_vertices_edit(surface.control_mesh(), record->solution.moved);
        for (int32_t v : record->solution.moved) applied.moved_from.push_back(surface.control_mesh().position(v));
        applied.report = record->solution.report;
        apply_charline_solution(surface, record->solution);  // throws only before the surface changes
        applied.charline_record = std::move(record);
        break;
      }
    }
  } catch (const Error& error) {
    Applied failed;  // nothing of what was prepared: the surface did not change
    failed.state = EntryState::failed;
    failed.vertices = std::move(applied.vertices);
    failed.diagnostics.push_back(as_diagnostic(error));
    return failed;
  }
  return applied;
}

void follow_ids(VertexIds& ids, const Entry& entry, const Applied& applied) {
  if (entry.kind == EntryKind::sweep && applied.state == EntryState::active) ids.apply(applied.edit, entry.id);
}

}  // namespace linea::model
