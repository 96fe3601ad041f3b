// The feature model of a surface: base mesh, ordered history, regeneration, undo and redo.
#include "core/model/feature_model.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/model/charline_entry.h"
#include "core/model/charline_record.h"
#include "core/model/level_directrix.h"
#include "core/model/replay.h"
#include "core/model/vertex_move.h"
#include "core/sweep/directrix_path.h"

namespace linea::model {
namespace {

const char* kind_name(EntryKind kind) {
  switch (kind) {
    case EntryKind::sweep:
      return "a sweep feature";
    case EntryKind::vertex_move:
      return "a control-point move";
    case EntryKind::crease:
      return "a crease edit";
    case EntryKind::character_line:
      return "a character line";
  }
  return "an entry";
}

std::string first_diagnostic(const Applied& applied) {
  if (applied.diagnostics.empty()) return "it does not fit";
  const sweep::Diagnostic& d = applied.diagnostics.front();
  return d.parameter + ": " + d.message;
}

}  // namespace

const Entry& FeatureModel::entry(std::size_t index) const {
  check_index(index, "index");
  return entries_[index];
}

const Applied& FeatureModel::applied(std::size_t index) const {
  check_index(index, "index");
  return applied_[index];
}

void FeatureModel::check_index(std::size_t index, const char* parameter) const {
  if (index >= entries_.size())
    throw Error(Status::out_of_range, std::string(parameter) + ": " + std::to_string(index) +
                                          " is past the " + std::to_string(entries_.size()) +
                                          " entries of the history");
}

// Both parts are made before either is kept: a base without its id table
// would make every later call see an empty table (out of memory in between).
void FeatureModel::start_recording(const subdiv::Surface& current) {
  if (base_) return;
  auto base = std::make_shared<const subdiv::Surface>(current.control_mesh().to_mesh_data(), current.options());
  VertexIds ids = VertexIds::identity(current.control_mesh().vertex_count());
  base_ = std::move(base);
  ids_ = std::move(ids);
}

void FeatureModel::reserve_append(std::size_t count) {
  entries_.reserve(entries_.size() + count);
  applied_.reserve(applied_.size() + count);
  undo_.reserve(undo_.size() + count);
}

// Runs after the surface changed, so it must not fail: the vectors were
// reserved, the moves do not allocate, and the id table, whose update does
// allocate, is marked stale on failure and rebuilt when next needed.
void FeatureModel::append(Entry entry, Applied applied, Entry undo_copy) noexcept {
  if (entry.kind == EntryKind::sweep) {
    try {
      ids_.apply(applied.edit, entry.id);  // as apply_entry does
    } catch (...) {
      ids_stale_ = true;
    }
  }
  Step step;
  step.kind = Step::Kind::insert;
  step.index = entries_.size();
  step.after = std::move(undo_copy);
  entries_.push_back(std::move(entry));
  applied_.push_back(std::move(applied));
  undo_.push_back(std::move(step));
  redo_.clear();
  ++next_id_;
}

// The id table replayed from the base and every applied edit: only after
// an allocation failed in the middle of an update.
void FeatureModel::refresh_ids() {
  if (!ids_stale_) return;
  VertexIds ids = VertexIds::identity(base_->control_mesh().vertex_count());
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].kind == EntryKind::sweep && applied_[i].state == EntryState::active)
      ids.apply(applied_[i].edit, entries_[i].id);
  ids_ = std::move(ids);
  ids_stale_ = false;
}

sweep::InsertionResult FeatureModel::insert_sweep(subdiv::Surface& current, const sweep::FeatureParams& params) {
  PreparedSweep prepared = prepare_sweep(current, params);
  if (prepared.insertion.result.diagnostics.empty()) commit_sweep(current, prepared);
  return std::move(prepared.insertion.result);
}

// The base of a first recording is made here but kept only by the commit,
// so that an insertion refused or abandoned in between leaves the model
// not recording, as it was.
FeatureModel::PreparedSweep FeatureModel::prepare_sweep(const subdiv::Surface& current,
                                                        const sweep::FeatureParams& params) {
  PreparedSweep prepared;
  if (!recording()) {
    prepared.base = std::make_shared<const subdiv::Surface>(current.control_mesh().to_mesh_data(), current.options());
    prepared.base_ids = VertexIds::identity(current.control_mesh().vertex_count());
  } else {
    refresh_ids();
  }
  const VertexIds& ids = recording() ? ids_ : prepared.base_ids;
  Entry& entry = prepared.entry;
  Applied& applied = prepared.applied;
  entry.id = next_id_;
  entry.kind = EntryKind::sweep;
  entry.params = params;
  prepared.insertion = sweep::prepare_insertion(current, params);
  // A curve directrix is kept as the curve (snapped again at regeneration);
  // a vertex path as persistent ids of the mesh before the insertion, and
  // one at a refined level as the control-mesh path it refines from
  // (model/level_directrix.h). A vertex beyond the mesh is left to the
  // checks, which refuse it.
  std::vector<int32_t> kept = params.directrix.vertices;
  const bool refined_path = params.insertion_level >= 1 && !kept.empty();
  if (refined_path && prepared.insertion.result.diagnostics.empty()) {
    const sweep::DirectrixPath normal = sweep::normalise_directrix(params.directrix);
    kept = control_path_of_level_path(current, params.insertion_level, normal.vertices, normal.closed);
    entry.params.directrix.closed = normal.closed;
  }
  bool in_range = true;
  for (int32_t v : kept) in_range = in_range && v >= 0 && static_cast<std::size_t>(v) < ids.size();
  if (in_range && !kept.empty()) {
    entry.vertices.reserve(kept.size());
    for (int32_t v : kept) entry.vertices.push_back(ids.id(v));
    applied.vertices = kept;
    applied.patch = capture_patch(current, ids, kept);
  }
  entry.params.directrix.vertices.clear();
  if (prepared.insertion.result.diagnostics.empty())
    for (int32_t v : prepared.insertion.result.edit.removed_vertices) applied.removed_ids.push_back(ids.id(v));
  prepared.undo_copy = entry;
  reserve_append(1);
  return prepared;
}

void FeatureModel::commit_sweep(subdiv::Surface& current, PreparedSweep& prepared) {
  sweep::commit_insertion(current, prepared.insertion);  // throws only before the surface changes
  if (prepared.base) {
    base_ = std::move(prepared.base);
    ids_ = std::move(prepared.base_ids);
  }
  prepared.applied.edit = std::move(prepared.insertion.result.edit);  // the caller reads it back with applied()
  prepared.applied.restore = prepared.insertion.result.restore;
  append(std::move(prepared.entry), std::move(prepared.applied), std::move(prepared.undo_copy));
}

FeatureModel::PreparedPattern FeatureModel::prepare_pattern(const subdiv::Surface& current,
                                                           const sweep::FeatureParams& params,
                                                           const std::vector<sweep::DirectrixParams>& selections) {
  PreparedPattern prepared;
  if (!recording()) {
    prepared.base = std::make_shared<const subdiv::Surface>(current.control_mesh().to_mesh_data(), current.options());
    prepared.base_ids = VertexIds::identity(current.control_mesh().vertex_count());
  } else {
    refresh_ids();
  }
  const VertexIds& ids = recording() ? ids_ : prepared.base_ids;
  for (const sweep::DirectrixParams& selection : selections) {
    for (int32_t v : selection.vertices)
      if (v < 0 || static_cast<std::size_t>(v) >= ids.size()) return PreparedPattern{};  // refused by the checks
    Entry entry;
    entry.params = params;
    entry.params.directrix = selection;
    entry.params.directrix.vertices.clear();
    // A moved vertex keeps its id, so the ids taken here hold for every member.
    entry.vertices.reserve(selection.vertices.size());
    for (int32_t v : selection.vertices) entry.vertices.push_back(ids.id(v));
    Applied applied;
    applied.vertices = selection.vertices;
    applied.patch = capture_patch(current, ids, selection.vertices);
    prepared.entries.push_back(std::move(entry));
    prepared.applied.push_back(std::move(applied));
  }
  prepared.undo_copies = prepared.entries;
  reserve_append(prepared.entries.size());
  return prepared;
}

void FeatureModel::commit_pattern(PreparedPattern prepared, std::vector<sweep::InsertionResult>& insertions) noexcept {
  if (prepared.entries.size() != insertions.size()) return;  // nothing was inserted
  if (prepared.base) {
    base_ = std::move(prepared.base);
    ids_ = std::move(prepared.base_ids);
  }
  for (std::size_t k = 0; k < insertions.size(); ++k) {
    prepared.entries[k].id = prepared.undo_copies[k].id = next_id_;
    prepared.applied[k].edit = std::move(insertions[k].edit);
    append(std::move(prepared.entries[k]), std::move(prepared.applied[k]), std::move(prepared.undo_copies[k]));
  }
}

void FeatureModel::move_vertex(subdiv::Surface& current, int32_t vertex, const mesh::Point3& position) {
  const bool was_recording = recording();
  Entry entry, undo_copy;
  Applied applied;
  try {
    start_recording(current);
    refresh_ids();
    if (vertex >= 0 && static_cast<std::size_t>(vertex) < ids_.size()) {
      entry.id = next_id_;
      entry.kind = EntryKind::vertex_move;
      entry.vertices = {ids_.id(vertex)};
      entry.position = position;
      applied.vertices = {vertex};
      applied.moved_from = {current.control_mesh().position(vertex)};
      undo_copy = entry;
      reserve_append(1);
    }
    applied.edit = move_control_vertex(current, vertex, position);  // throws for a bad vertex or position
  } catch (...) {
    if (!was_recording) *this = FeatureModel();
    throw;
  }
  append(std::move(entry), std::move(applied), std::move(undo_copy));
}

// Solved before anything changes (a line that does not fit throws, naming
// the field); the base of a first recording is made aside and kept only
// once the vertices moved, like a sweep's.
charline::FeatureReport FeatureModel::apply_character_line(subdiv::Surface& current,
                                                           const bspline_model::CharlineParams& params) {
  std::shared_ptr<const subdiv::Surface> base;
  VertexIds base_ids;
  if (!recording()) {
    base = std::make_shared<const subdiv::Surface>(current.control_mesh().to_mesh_data(), current.options());
    base_ids = VertexIds::identity(current.control_mesh().vertex_count());
  } else {
    refresh_ids();
  }
  std::shared_ptr<const CharlineRecord> record = solve_and_record(current, base ? base_ids : ids_, params);
  const CharlineSolution& solution = record->solution;
  Entry entry;
  entry.id = next_id_;
  entry.kind = EntryKind::character_line;
  entry.charline = params;
  Entry undo_copy = entry;
  Applied applied;
  applied.edit = moved_vertices_edit(current.control_mesh(), solution.moved);
  applied.report = solution.report;
  applied.charline_record = record;
  for (int32_t v : solution.moved) applied.moved_from.push_back(current.control_mesh().position(v));
  charline::FeatureReport report = solution.report;
  reserve_append(1);
  apply_charline_solution(current, solution);  // throws only before the surface changes
  if (base) {
    base_ = std::move(base);
    ids_ = std::move(base_ids);
  }
  append(std::move(entry), std::move(applied), std::move(undo_copy));
  return report;
}

void FeatureModel::set_crease(subdiv::Surface& current, const std::vector<int32_t>& vertices, double sharpness) {
  if (!recording()) {  // part of the base to come
    if (vertices.size() == 2) return current.set_edge_sharpness(vertices[0], vertices[1], sharpness);
    return current.set_vertex_sharpness(vertices[0], sharpness);
  }
  refresh_ids();
  Entry entry;
  entry.id = next_id_;
  entry.kind = EntryKind::crease;
  for (int32_t v : vertices)
    if (v >= 0 && static_cast<std::size_t>(v) < ids_.size()) entry.vertices.push_back(ids_.id(v));
  entry.sharpness = sharpness;
  Applied applied;
  applied.vertices = vertices;
  Entry undo_copy = entry;
  reserve_append(1);
  if (vertices.size() == 2)
    current.set_edge_sharpness(vertices[0], vertices[1], sharpness);  // throws for a bad edge
  else
    current.set_vertex_sharpness(vertices[0], sharpness);
  append(std::move(entry), std::move(applied), std::move(undo_copy));
}

void FeatureModel::set_edge_crease(subdiv::Surface& current, int32_t v0, int32_t v1, double sharpness) {
  set_crease(current, {v0, v1}, sharpness);
}

void FeatureModel::set_vertex_crease(subdiv::Surface& current, int32_t vertex, double sharpness) {
  set_crease(current, {vertex}, sharpness);
}

// Starts from the kept checkpoint when it stands at or before `first`,
// else from the base; the entries before the start keep what applying them
// gave. When `first` lies beyond the start, the state just before it is kept
// as the next checkpoint (one copy of the control mesh), so that the next
// edit there re-applies nothing before it.
FeatureModel::Regenerated FeatureModel::regenerate(std::vector<Entry> entries, std::size_t first,
                                                   const PendingDirectrix* pending) {
  Regenerated out;
  std::size_t start = 0;
  if (checkpoint_ && checkpoint_->index <= first && checkpoint_->index <= entries.size()) {
    start = checkpoint_->index;
    out.surface = std::make_unique<subdiv::Surface>(*checkpoint_->surface);
    out.ids = checkpoint_->ids;
  } else {
    out.surface = std::make_unique<subdiv::Surface>(*base_);
    out.ids = VertexIds::identity(base_->control_mesh().vertex_count());
  }
  out.first = first;
  out.entries = std::move(entries);
  out.applied.reserve(out.entries.size());
  out.applied.assign(applied_.begin(), applied_.begin() + static_cast<std::ptrdiff_t>(start));
  // The character lines' records of their last application, by entry id.
  std::unordered_map<int32_t, const CharlineRecord*> records;
  for (std::size_t i = start; i < entries_.size(); ++i)
    if (applied_[i].charline_record) records[entries_[i].id] = applied_[i].charline_record.get();
  std::size_t solved = 0, reused = 0;
  for (std::size_t i = start; i < out.entries.size(); ++i) {
    if (i == first && first > start) {
      auto checkpoint = std::make_shared<Checkpoint>();
      checkpoint->index = first;
      checkpoint->surface = std::make_shared<const subdiv::Surface>(*out.surface);
      checkpoint->ids = out.ids;
      out.checkpoint = std::move(checkpoint);
    }
    Entry& entry = out.entries[i];
    if (pending && pending->index == i) {
      entry.vertices.clear();
      const std::size_t count = out.surface->control_mesh().vertex_count();
      // A path at a refined level is kept as the control-mesh path it refines from.
      std::vector<int32_t> given = pending->vertices;
      if (entry.kind == EntryKind::sweep && entry.params.insertion_level >= 1 && !given.empty()) {
        sweep::DirectrixParams directrix = entry.params.directrix;
        directrix.vertices = given;
        const sweep::DirectrixPath normal = sweep::normalise_directrix(directrix);
        given = control_path_of_level_path(*out.surface, entry.params.insertion_level, normal.vertices,
                                           normal.closed);
        entry.params.directrix.closed = normal.closed;
      }
      for (std::size_t k = 0; k < given.size(); ++k) {
        const int32_t v = given[k];
        if (v < 0 || static_cast<std::size_t>(v) >= count)
          throw Error(Status::invalid_argument,
                      "params.directrix[" + std::to_string(k) + "]: vertex " + std::to_string(v) +
                          " does not exist before entry " + std::to_string(i) + " (the control mesh has " +
                          std::to_string(count) + " vertices there)");
        entry.vertices.push_back(out.ids.id(v));
      }
    }
    const auto record = records.find(entry.id);
    out.applied.push_back(apply_entry(*out.surface, out.ids, entry, record == records.end() ? nullptr : record->second));
    follow_ids(out.ids, entry, out.applied.back());
    if (entry.kind == EntryKind::character_line && out.applied.back().state == EntryState::active)
      ++(out.applied.back().reused ? reused : solved);
  }
  last_charline_solves_ = solved;
  last_charline_reuses_ = reused;
  last_start_ = start;
  last_reapplied_ = out.entries.size() > start ? out.entries.size() - start : 0;
  return out;
}

// A regeneration that gives back the same topology (an undo of a control-point
// move or of a local rebuild, a suppressed move, ...) keeps the refined levels
// and recomputes only what the changed positions reach; one that changes it
// (an insertion undone, a feature deleted or suppressed, ...) keeps them too,
// the faces it did not change matched through the persistent vertex ids, and
// updates them where it did. The adoption is the one step that may fail (out
// of memory), and it fails before anything changes.
void FeatureModel::commit(subdiv::Surface& current, Regenerated regenerated) {
  if (current.refined_level() > 0 && !regenerated.surface->adopt_refined_levels(current)) {
    refresh_ids();
    std::vector<int32_t> same(regenerated.ids.size());
    for (std::size_t v = 0; v < same.size(); ++v) same[v] = ids_.index(regenerated.ids.id(static_cast<int32_t>(v)));
    regenerated.surface->adopt_refined_levels_across(current, same);
  }
  if (regenerated.checkpoint)
    checkpoint_ = std::move(regenerated.checkpoint);
  else if (checkpoint_ && checkpoint_->index > regenerated.first)
    checkpoint_.reset();  // it holds an entry that changed
  current = std::move(*regenerated.surface);
  entries_ = std::move(regenerated.entries);
  applied_ = std::move(regenerated.applied);
  ids_ = std::move(regenerated.ids);
  ids_stale_ = false;
}

// The step that replaces entry `index` as it is now by `after`.
FeatureModel::Step FeatureModel::replacing(std::size_t index, Entry after) const {
  Step step;
  step.kind = Step::Kind::replace;
  step.index = index;
  step.before = entries_[index];
  step.after = std::move(after);
  return step;
}

std::vector<sweep::Diagnostic> FeatureModel::set_params(subdiv::Surface& current, std::size_t index,
                                                        const sweep::FeatureParams& params) {
  check_index(index, "index");
  if (entries_[index].kind != EntryKind::sweep)
    throw Error(Status::invalid_argument, "index: entry " + std::to_string(index) + " is " +
                                              kind_name(entries_[index].kind) + ", not a sweep feature");
  if (params.directrix.vertices == applied_[index].vertices) {
    Step step = replacing(index, entries_[index]);
    step.after.params = params;
    step.after.params.directrix.vertices.clear();
    if (rebuild_locally(current, index, step.after, undo_)) {
      undo_.push_back(std::move(step));
      redo_.clear();
      last_edit_local_ = true;
      return {};
    }
  }
  std::vector<Entry> entries = entries_;
  entries[index].params = params;
  entries[index].params.directrix.vertices.clear();
  const PendingDirectrix pending{index, params.directrix.vertices};
  return replace_entry(current, std::move(entries), index, &pending);
}

std::vector<sweep::Diagnostic> FeatureModel::replace_entry(subdiv::Surface& current, std::vector<Entry> entries,
                                                           std::size_t index, const PendingDirectrix* pending) {
  Regenerated regenerated = regenerate(std::move(entries), index, pending);
  const Applied& edited = regenerated.applied[index];
  if (edited.state == EntryState::failed) return edited.diagnostics;
  Step step = replacing(index, regenerated.entries[index]);
  undo_.reserve(undo_.size() + 1);  // nothing may fail once the surface changed
  commit(current, std::move(regenerated));
  undo_.push_back(std::move(step));
  redo_.clear();
  last_edit_local_ = false;
  return {};
}

// The local path of set_params, and of the undo and redo of such an edit:
// entry `index` becomes `target`, the same sweep with other parameters
// along the same directrix, when the edit keeps the shape of its edit and no
// later entry reads a vertex this feature added (or has failed, and might
// fit again). Room for the step is made in `receiving` before the surface
// changes. False, changing nothing, otherwise: the caller regenerates.
bool FeatureModel::rebuild_locally(subdiv::Surface& current, std::size_t index, Entry target,
                                   std::vector<Step>& receiving) {
  refresh_ids();
  const Entry& entry = entries_[index];
  const Applied& applied = applied_[index];
  if (entry.suppressed || applied.state != EntryState::active || !applied.patch) return false;
  if (target.kind != EntryKind::sweep || target.id != entry.id || target.suppressed ||
      target.vertices != entry.vertices || !target.params.directrix.snap_curve.empty())
    return false;
  std::vector<std::size_t> lines;  // later active character lines: checked once the new positions are known
  for (std::size_t j = index + 1; j < entries_.size(); ++j) {
    if (applied_[j].state == EntryState::failed) return false;
    if (applied_[j].state != EntryState::active) continue;
    if (entries_[j].kind == EntryKind::character_line) {
      if (!applied_[j].charline_record) return false;
      lines.push_back(j);
      continue;
    }
    const std::vector<VertexId>& read =
        entries_[j].kind == EntryKind::sweep ? (applied_[j].patch ? applied_[j].patch->read : entries_[j].vertices)
                                             : entries_[j].vertices;
    if (entries_[j].kind == EntryKind::sweep && !applied_[j].patch) return false;
    for (VertexId id : read)
      if (id.owner == entry.id) return false;
  }
  const std::optional<PatchBuild> before = build_on_patch(*applied.patch, resolved_params(entry, applied.vertices));
  const std::optional<PatchBuild> after = build_on_patch(*applied.patch, resolved_params(target, applied.vertices));
  if (!before || !after || before->shape != after->shape) return false;
  std::vector<int32_t> vertices;
  for (std::size_t t = 0; t < after->positions.size(); ++t) {
    const int32_t v = ids_.index({entry.id, static_cast<int32_t>(t)});
    if (v < 0) return false;
    vertices.push_back(v);
  }
  for (int32_t v : vertices)
    if (current.control_mesh().vertex_sharpness(v) > 0.0) return false;  // a corner edit: regenerate
  // Each later line must still read what it read: its recorded mesh with
  // this feature's vertices moved is the mesh before it after the edit.
  std::vector<std::shared_ptr<const CharlineRecord>> records;
  for (std::size_t j : lines) {
    const CharlineRecord& record = *applied_[j].charline_record;
    mesh::MeshData before_line = *record.before;
    for (std::size_t t = 0; t < after->positions.size(); ++t) {
      const int32_t v = record.ids.index({entry.id, static_cast<int32_t>(t)});
      if (v < 0 || static_cast<std::size_t>(v) >= before_line.vertex_count()) return false;
      for (std::size_t c = 0; c < 3; ++c)
        before_line.positions[3 * static_cast<std::size_t>(v) + c] = after->positions[t][c];
    }
    if (!charline_reusable(record, before_line, current.options())) return false;
    records.push_back(reapplied_record(record, std::move(before_line), record.ids));
  }
  target.params.directrix.vertices.clear();
  receiving.reserve(receiving.size() + 1);  // nothing below may fail once the surface changed
  move_control_vertices(current, vertices, after->positions);
  if (checkpoint_ && checkpoint_->index > index) checkpoint_.reset();  // it holds the old positions
  entries_[index] = std::move(target);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    applied_[lines[k]].charline_record = std::move(records[k]);
    applied_[lines[k]].reused = true;
  }
  last_charline_solves_ = 0;
  last_charline_reuses_ = lines.size();
  return true;
}

std::vector<sweep::Diagnostic> FeatureModel::set_charline_params(subdiv::Surface& current, std::size_t index,
                                                                const bspline_model::CharlineParams& params) {
  check_index(index, "index");
  if (entries_[index].kind != EntryKind::character_line)
    throw Error(Status::invalid_argument, "index: entry " + std::to_string(index) + " is " +
                                              kind_name(entries_[index].kind) + ", not a character line");
  std::vector<Entry> entries = entries_;
  entries[index].charline = params;
  return replace_entry(current, std::move(entries), index);
}

void FeatureModel::set_suppressed(subdiv::Surface& current, std::size_t index, bool suppressed) {
  check_index(index, "index");
  if (entries_[index].suppressed == suppressed) return;  // nothing to do, nothing to undo
  Step step = replacing(index, entries_[index]);
  step.after.suppressed = suppressed;
  last_change_in_place_ = index + 1 == entries_.size() && change_last_in_place(current, true, &step.after, undo_);
  if (last_change_in_place_) {
    undo_.push_back(std::move(step));
    redo_.clear();
    return;
  }
  Regenerated regenerated = regenerate(stepped(step, true), index);
  undo_.reserve(undo_.size() + 1);  // nothing may fail once the surface changed
  commit(current, std::move(regenerated));
  undo_.push_back(std::move(step));
  redo_.clear();
}

void FeatureModel::remove(subdiv::Surface& current, std::size_t index) {
  check_index(index, "index");
  Step step;
  step.kind = Step::Kind::remove;
  step.index = index;
  step.before = entries_[index];
  last_change_in_place_ = index + 1 == entries_.size() && change_last_in_place(current, true, nullptr, undo_);
  if (last_change_in_place_) {
    undo_.push_back(std::move(step));
    redo_.clear();
    return;
  }
  Regenerated regenerated = regenerate(stepped(step, true), index);
  undo_.reserve(undo_.size() + 1);  // nothing may fail once the surface changed
  commit(current, std::move(regenerated));
  undo_.push_back(std::move(step));
  redo_.clear();
}

void FeatureModel::reorder(subdiv::Surface& current, std::size_t from, std::size_t to) {
  check_index(from, "from");
  check_index(to, "to");
  if (from == to) return;
  Step step;
  step.kind = Step::Kind::reorder;
  step.index = from;
  step.to = to;
  Regenerated regenerated = regenerate(stepped(step, true), std::min(from, to));
  std::unordered_set<int32_t> active;
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (applied_[i].state == EntryState::active) active.insert(entries_[i].id);
  for (std::size_t i = 0; i < regenerated.entries.size(); ++i) {
    if (regenerated.applied[i].state == EntryState::failed && active.count(regenerated.entries[i].id))
      throw Error(Status::invalid_argument, "to: moving entry " + std::to_string(from) + " to " +
                                                std::to_string(to) + " would make the entry then at " +
                                                std::to_string(i) + " fail (" +
                                                first_diagnostic(regenerated.applied[i]) + ")");
  }
  undo_.reserve(undo_.size() + 1);  // nothing may fail once the surface changed
  commit(current, std::move(regenerated));
  undo_.push_back(std::move(step));
  redo_.clear();
}

// The entries after (forward) or before (backward) a step.
std::vector<Entry> FeatureModel::stepped(const Step& step, bool forward) const {
  std::vector<Entry> entries = entries_;
  const auto at = [&](std::size_t i) { return entries.begin() + static_cast<std::ptrdiff_t>(i); };
  switch (step.kind) {
    case Step::Kind::insert:
      if (forward)
        entries.insert(at(step.index), step.after);
      else
        entries.erase(at(step.index));
      break;
    case Step::Kind::replace:
      entries[step.index] = forward ? step.after : step.before;
      break;
    case Step::Kind::remove:
      if (forward)
        entries.erase(at(step.index));
      else
        entries.insert(at(step.index), step.before);
      break;
    case Step::Kind::reorder: {
      const std::size_t from = forward ? step.index : step.to, to = forward ? step.to : step.index;
      Entry moved = entries[from];
      entries.erase(at(from));
      entries.insert(at(to), std::move(moved));
      break;
    }
  }
  return entries;
}

// Entries before this one are the same on both sides of the step.
std::size_t FeatureModel::first_affected(const Step& step) {
  return step.kind == Step::Kind::reorder ? std::min(step.index, step.to) : step.index;
}

// An undo or redo carried out on the surface as it stands, in O(size of the
// step), where the step allows it: the local rebuild of a sweep's
// parameters (both ways), and any step that changes the last entry alone
// (change_last_in_place). Either gives what the regeneration would give.
// False, changing nothing, otherwise.
bool FeatureModel::step_in_place(subdiv::Surface& current, const Step& step, bool forward,
                                 std::vector<Step>& receiving) {
  const std::size_t size = entries_.size();
  switch (step.kind) {
    case Step::Kind::replace: {
      const Entry& target = forward ? step.after : step.before;
      if (step.index < size && entries_[step.index].kind == EntryKind::sweep &&
          rebuild_locally(current, step.index, target, receiving))
        return true;
      return step.index + 1 == size && change_last_in_place(current, true, &target, receiving);
    }
    case Step::Kind::insert:
      if (forward) return step.index == size && change_last_in_place(current, false, &step.after, receiving);
      return step.index + 1 == size && change_last_in_place(current, true, nullptr, receiving);
    case Step::Kind::remove:
      if (forward) return step.index + 1 == size && change_last_in_place(current, true, nullptr, receiving);
      return step.index == size && change_last_in_place(current, false, &step.before, receiving);
    case Step::Kind::reorder:
      break;
  }
  return false;
}

// Whether the surface can be given back as it was before the last entry,
// in place: a sweep made by a region edit of its own (not through a finer
// level, whose insertion replaced the whole surface, nor as a pattern
// member), a control-point move, a character line. A crease edit copies
// the control mesh anyway (Surface::set_edge_sharpness): it regenerates.
bool FeatureModel::last_revertible() const {
  const Entry& entry = entries_.back();
  const Applied& applied = applied_.back();
  switch (entry.kind) {
    case EntryKind::sweep:
      return applied.restore && applied.removed_ids.size() == applied.edit.removed_vertices.size();
    case EntryKind::vertex_move:
    case EntryKind::character_line:
      return applied.moved_from.size() == applied.edit.added_vertices.size();
    case EntryKind::crease:
      break;
  }
  return false;
}

// The last entry, active, taken back: a sweep's region edit reverted (the
// mesh and the ids as they were before it, bit for bit), a move's or a
// line's vertices put back where they were. Throws only before the surface
// changes.
void FeatureModel::take_back_last(subdiv::Surface& current) {
  const Applied& applied = applied_.back();
  if (entries_.back().kind != EntryKind::sweep) {
    move_control_vertices(current, applied.edit.added_vertices, applied.moved_from);
    return;
  }
  current.revert_region(applied.edit, *applied.restore);
  try {
    ids_.revert(applied.edit, applied.removed_ids);
  } catch (...) {
    ids_stale_ = true;  // rebuilt from the history before next use
  }
}

// A change of the last entry alone (the entries before it stay as they
// are): the entry there now (`replaces_last`) gives way to `after` (nullptr:
// none), on the surface as it stands, which is what a regeneration would
// re-apply `after` to. Done when at most one side touches the surface: an
// active entry taken back (its new form, if any, suppressed), or a new form
// applied where the old one was not active (a line is solved again, as the
// regeneration would: its record went with its old form). False, changing
// nothing, otherwise.
bool FeatureModel::change_last_in_place(subdiv::Surface& current, bool replaces_last, const Entry* after,
                                        std::vector<Step>& receiving) {
  if (replaces_last && entries_.empty()) return false;
  const bool old_active = replaces_last && applied_.back().state == EntryState::active;
  const bool new_applies = after && !after->suppressed;
  if (old_active && (new_applies || !last_revertible())) return false;
  if (old_active && after && after->vertices != entries_.back().vertices) return false;
  if (new_applies && after->kind == EntryKind::crease) return false;
  refresh_ids();
  entries_.reserve(entries_.size() + 1);
  applied_.reserve(applied_.size() + 1);
  receiving.reserve(receiving.size() + 1);
  Entry next;
  Applied applied;
  if (after) {
    next = *after;
    // An entry taken back leaves the mesh before it, where its selection
    // resolves to what it did before; apply_entry changes nothing otherwise.
    if (old_active) {
      applied.state = EntryState::suppressed;
      applied.vertices = applied_.back().vertices;
    } else {
      applied = apply_entry(current, ids_, next);  // a throwing call changes nothing
    }
  }
  if (old_active) take_back_last(current);  // the one change that may throw, before it changes anything
  if (replaces_last) {
    entries_.pop_back();
    applied_.pop_back();
  }
  if (after) {
    const bool line = next.kind == EntryKind::character_line && applied.state == EntryState::active;
    entries_.push_back(std::move(next));
    applied_.push_back(std::move(applied));
    if (!old_active) {
      try {
        follow_ids(ids_, entries_.back(), applied_.back());
      } catch (...) {
        ids_stale_ = true;
      }
    }
    last_charline_solves_ = line ? 1 : 0;
  } else {
    last_charline_solves_ = 0;
  }
  last_charline_reuses_ = 0;
  if (checkpoint_ && checkpoint_->index > entries_.size()) checkpoint_.reset();
  return true;
}

void FeatureModel::undo(subdiv::Surface& current) {
  if (undo_.empty()) throw Error(Status::out_of_range, "surface: there is nothing to undo");
  last_change_in_place_ = step_in_place(current, undo_.back(), false, redo_);
  if (!last_change_in_place_) {
    Regenerated regenerated = regenerate(stepped(undo_.back(), false), first_affected(undo_.back()));
    redo_.reserve(redo_.size() + 1);
    commit(current, std::move(regenerated));
  }
  redo_.push_back(std::move(undo_.back()));
  undo_.pop_back();
}

void FeatureModel::redo(subdiv::Surface& current) {
  if (redo_.empty()) throw Error(Status::out_of_range, "surface: there is nothing to redo");
  last_change_in_place_ = step_in_place(current, redo_.back(), true, undo_);
  if (!last_change_in_place_) {
    Regenerated regenerated = regenerate(stepped(redo_.back(), true), first_affected(redo_.back()));
    undo_.reserve(undo_.size() + 1);
    commit(current, std::move(regenerated));
  }
  undo_.push_back(std::move(redo_.back()));
  redo_.pop_back();
}

FeatureModel FeatureModel::rebuild(std::shared_ptr<const subdiv::Surface> base, std::vector<Entry> entries,
                                   int32_t next_id, std::unique_ptr<subdiv::Surface>& surface) {
  FeatureModel model;
  model.base_ = std::move(base);
  model.next_id_ = next_id;
  Regenerated regenerated = model.regenerate(std::move(entries), 0);
  surface = std::move(regenerated.surface);
  model.entries_ = std::move(regenerated.entries);
  model.applied_ = std::move(regenerated.applied);
  model.ids_ = std::move(regenerated.ids);
  return model;
}

}  // namespace linea::model
