// The feature model of a surface: base mesh, ordered history, regeneration, undo and redo.
#include "core/model/feature_model.h"

#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/model/replay.h"
#include "core/model/vertex_move.h"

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

void FeatureModel::start_recording(const subdiv::Surface& current) {
  if (base_) return;
  base_ = std::make_shared<const subdiv::Surface>(current.control_mesh().to_mesh_data(), current.options());
  ids_ = VertexIds::identity(current.control_mesh().vertex_count());
}

std::vector<VertexId> FeatureModel::ids_of(const std::vector<int32_t>& vertices) const {
  std::vector<VertexId> ids;
  ids.reserve(vertices.size());
  for (int32_t v : vertices) ids.push_back(ids_.id(v));
  return ids;
}

void FeatureModel::append(Entry entry, Applied applied) {
  if (entry.kind == EntryKind::sweep) ids_.apply(applied.edit, entry.id);  // as apply_entry does
  Step step;
  step.kind = Step::Kind::insert;
  step.index = entries_.size();
  step.after = entry;
  entries_.push_back(std::move(entry));
  applied_.push_back(std::move(applied));
  undo_.push_back(std::move(step));
  redo_.clear();
  ++next_id_;
}

sweep::InsertionResult FeatureModel::insert_sweep(subdiv::Surface& current, const sweep::FeatureParams& params) {
  const bool was_recording = recording();
  if (!was_recording) start_recording(current);
  sweep::InsertionResult result;
  try {
    result = sweep::insert_feature(current, params);
  } catch (...) {
    if (!was_recording) *this = FeatureModel();
    throw;
  }
  if (!result.diagnostics.empty()) {
    if (!was_recording) *this = FeatureModel();  // nothing recorded: stay as before
    return result;
  }
  Entry entry;
  entry.id = next_id_;
  entry.kind = EntryKind::sweep;
  entry.params = params;
  // A curve directrix is kept as the curve (snapped again at regeneration);
  // a vertex path as persistent ids of the mesh before the insertion.
  const bool by_curve = params.directrix.vertices.empty();
  Applied applied;
  if (!by_curve) {
    entry.vertices = ids_of(params.directrix.vertices);
    applied.vertices = params.directrix.vertices;
  }
  entry.params.directrix.vertices.clear();
  applied.edit = result.edit;
  append(std::move(entry), std::move(applied));
  return result;
}

void FeatureModel::record_pattern(const subdiv::Surface& current, const sweep::FeatureParams& params,
                                  const std::vector<sweep::DirectrixParams>& selections,
                                  const std::vector<sweep::InsertionResult>& insertions) {
  start_recording(current);  // a no-op when called before the pattern, as it should be
  std::vector<sweep::DirectrixParams> pending = selections;  // followed as insert_pattern does
  for (std::size_t k = 0; k < insertions.size() && k < pending.size(); ++k) {
    Entry entry;
    entry.id = next_id_;
    entry.params = params;
    entry.params.directrix = pending[k];
    entry.vertices = ids_of(pending[k].vertices);
    Applied applied;
    applied.vertices = pending[k].vertices;
    entry.params.directrix.vertices.clear();
    applied.edit = insertions[k].edit;
    std::unordered_map<int32_t, int32_t> moved(applied.edit.moved_vertices.begin(), applied.edit.moved_vertices.end());
    for (std::size_t later = k + 1; later < pending.size() && !moved.empty(); ++later)
      for (int32_t& v : pending[later].vertices)
        if (moved.count(v)) v = moved[v];
    append(std::move(entry), std::move(applied));
  }
}

void FeatureModel::move_vertex(subdiv::Surface& current, int32_t vertex, const mesh::Point3& position) {
  const bool was_recording = recording();
  if (!was_recording) start_recording(current);
  Applied applied;
  try {
    applied.edit = move_control_vertex(current, vertex, position);
  } catch (...) {
    if (!was_recording) *this = FeatureModel();
    throw;
  }
  Entry entry;
  entry.id = next_id_;
  entry.kind = EntryKind::vertex_move;
  entry.vertices = {ids_.id(vertex)};
  entry.position = position;
  applied.vertices = {vertex};
  append(std::move(entry), std::move(applied));
}

void FeatureModel::set_edge_crease(subdiv::Surface& current, int32_t v0, int32_t v1, double sharpness) {
  if (!recording()) return current.set_edge_sharpness(v0, v1, sharpness);  // part of the base to come
  current.set_edge_sharpness(v0, v1, sharpness);
  Entry entry;
  entry.id = next_id_;
  entry.kind = EntryKind::crease;
  entry.vertices = ids_of({v0, v1});
  entry.sharpness = sharpness;
  Applied applied;
  applied.vertices = {v0, v1};
  append(std::move(entry), std::move(applied));
}

void FeatureModel::set_vertex_crease(subdiv::Surface& current, int32_t vertex, double sharpness) {
  if (!recording()) return current.set_vertex_sharpness(vertex, sharpness);
  current.set_vertex_sharpness(vertex, sharpness);
  Entry entry;
  entry.id = next_id_;
  entry.kind = EntryKind::crease;
  entry.vertices = ids_of({vertex});
  entry.sharpness = sharpness;
  Applied applied;
  applied.vertices = {vertex};
  append(std::move(entry), std::move(applied));
}

FeatureModel::Regenerated FeatureModel::regenerate(std::vector<Entry> entries, const PendingDirectrix* pending) const {
  Regenerated out;
  out.surface = std::make_unique<subdiv::Surface>(*base_);
  out.ids = VertexIds::identity(base_->control_mesh().vertex_count());
  out.entries = std::move(entries);
  out.applied.reserve(out.entries.size());
  for (std::size_t i = 0; i < out.entries.size(); ++i) {
    Entry& entry = out.entries[i];
    if (pending && pending->index == i) {
      entry.vertices.clear();
      const std::size_t count = out.surface->control_mesh().vertex_count();
      for (std::size_t k = 0; k < pending->vertices.size(); ++k) {
        const int32_t v = pending->vertices[k];
        if (v < 0 || static_cast<std::size_t>(v) >= count)
          throw Error(Status::invalid_argument,
                      "params.directrix[" + std::to_string(k) + "]: vertex " + std::to_string(v) +
                          " does not exist before entry " + std::to_string(i) + " (the control mesh has " +
                          std::to_string(count) + " vertices there)");
        entry.vertices.push_back(out.ids.id(v));
      }
    }
    out.applied.push_back(apply_entry(*out.surface, out.ids, entry));
  }
  return out;
}

void FeatureModel::commit(subdiv::Surface& current, Regenerated regenerated) {
  current = std::move(*regenerated.surface);
  entries_ = std::move(regenerated.entries);
  applied_ = std::move(regenerated.applied);
  ids_ = std::move(regenerated.ids);
}

std::vector<sweep::Diagnostic> FeatureModel::set_params(subdiv::Surface& current, std::size_t index,
                                                        const sweep::FeatureParams& params) {
  check_index(index, "index");
  if (entries_[index].kind != EntryKind::sweep)
    throw Error(Status::invalid_argument, "index: entry " + std::to_string(index) + " is " +
                                              kind_name(entries_[index].kind) + ", not a sweep feature");
  std::vector<Entry> entries = entries_;
  entries[index].params = params;
  entries[index].params.directrix.vertices.clear();
  const PendingDirectrix pending{index, params.directrix.vertices};
  Regenerated regenerated = regenerate(std::move(entries), &pending);
  const Applied& edited = regenerated.applied[index];
  if (edited.state == EntryState::failed) return edited.diagnostics;
  Step step;
  step.kind = Step::Kind::replace;
  step.index = index;
  step.before = entries_[index];
  step.after = regenerated.entries[index];
  commit(current, std::move(regenerated));
  undo_.push_back(std::move(step));
  redo_.clear();
  return {};
}

void FeatureModel::set_suppressed(subdiv::Surface& current, std::size_t index, bool suppressed) {
  check_index(index, "index");
  if (entries_[index].suppressed == suppressed) return;  // nothing to do, nothing to undo
  Step step;
  step.kind = Step::Kind::replace;
  step.index = index;
  step.before = entries_[index];
  step.after = entries_[index];
  step.after.suppressed = suppressed;
  commit(current, regenerate(stepped(step, true)));
  undo_.push_back(std::move(step));
  redo_.clear();
}

void FeatureModel::remove(subdiv::Surface& current, std::size_t index) {
  check_index(index, "index");
  Step step;
  step.kind = Step::Kind::remove;
  step.index = index;
  step.before = entries_[index];
  commit(current, regenerate(stepped(step, true)));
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
  Regenerated regenerated = regenerate(stepped(step, true));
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

void FeatureModel::undo(subdiv::Surface& current) {
  if (undo_.empty()) throw Error(Status::out_of_range, "surface: there is nothing to undo");
  commit(current, regenerate(stepped(undo_.back(), false)));
  redo_.push_back(std::move(undo_.back()));
  undo_.pop_back();
}

void FeatureModel::redo(subdiv::Surface& current) {
  if (redo_.empty()) throw Error(Status::out_of_range, "surface: there is nothing to redo");
  commit(current, regenerate(stepped(redo_.back(), true)));
  undo_.push_back(std::move(redo_.back()));
  redo_.pop_back();
}

FeatureModel FeatureModel::rebuild(std::shared_ptr<const subdiv::Surface> base, std::vector<Entry> entries,
                                   int32_t next_id, std::unique_ptr<subdiv::Surface>& surface) {
  FeatureModel model;
  model.base_ = std::move(base);
  model.next_id_ = next_id;
  Regenerated regenerated = model.regenerate(std::move(entries));
  surface = std::move(regenerated.surface);
  model.entries_ = std::move(regenerated.entries);
  model.applied_ = std::move(regenerated.applied);
  model.ids_ = std::move(regenerated.ids);
  return model;
}

}  // namespace linea::model
