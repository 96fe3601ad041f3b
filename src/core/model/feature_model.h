// The feature model of a surface: base mesh, ordered history, regeneration, undo and redo.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/model/history_entry.h"
#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"

namespace linea::model {

// The surface an owner holds is the base mesh with every active entry of
// the history applied in order. The model starts recording at the first
// feature or control-point edit (the surface as it is then becomes the
// base), so a surface nobody edits costs nothing. Appending an entry applies
// it to the current surface; changing an earlier one regenerates from the
// first affected entry on: the entries from there are re-applied to the
// surface as it was just before it (a kept checkpoint, else the base), and
// one that no longer fits is marked failed with its diagnostics instead of
// stopping the others. A change of the last entry alone (its insertion
// undone, its suppression, ...) and the undo and redo of a local rebuild
// are done in place instead (step_in_place). Every
// operation builds the new state completely before it commits, so a refused
// one changes nothing. Undo steps keep the entries they changed, never
// meshes: O(size of the change) each.
class FeatureModel {
 public:
  bool recording() const { return base_ != nullptr; }
  std::size_t size() const { return entries_.size(); }
  // Throw Error(out_of_range) naming `index`.
  const Entry& entry(std::size_t index) const;
  const Applied& applied(std::size_t index) const;
  const subdiv::Surface* base() const { return base_.get(); }
  int32_t next_id() const { return next_id_; }

  // Appending; `current` is the surface this model describes. The edit of
  // the insertion is moved into the history (read it with applied()).
  sweep::InsertionResult insert_sweep(subdiv::Surface& current, const sweep::FeatureParams& params);
  // insert_sweep in two steps, for a caller that makes its own outputs from
  // the prepared insertion before the surface changes. prepare_sweep changes
  // nothing that can be seen (it may make room in the history); when its
  // insertion holds diagnostics the call is over. commit_sweep applies it and
  // records the entry; it throws (out of memory) only before the surface
  // changes, and then leaves the model as it was.
  struct PreparedSweep {
    sweep::PreparedInsertion insertion;
    Entry entry, undo_copy;
    Applied applied;
    std::shared_ptr<const subdiv::Surface> base;  // the first recording: the base and its ids
    VertexIds base_ids;
  };
  PreparedSweep prepare_sweep(const subdiv::Surface& current, const sweep::FeatureParams& params);
  void commit_sweep(subdiv::Surface& current, PreparedSweep& prepared);
  // Makes `current` the base if nothing is recorded yet (before an edit the
  // model records afterwards, such as a pattern).
  void start_recording(const subdiv::Surface& current);
  // A pattern is recorded in two steps around sweep::insert_pattern: the
  // entries are made on the surface before it (changing nothing that can be
  // seen), and committed (without failing) with the members' edits, which
  // are moved into the history.
  struct PreparedPattern {
    std::vector<Entry> entries, undo_copies;
    std::vector<Applied> applied;
    std::shared_ptr<const subdiv::Surface> base;  // the first recording: the base and its ids
    VertexIds base_ids;
  };
  PreparedPattern prepare_pattern(const subdiv::Surface& current, const sweep::FeatureParams& params,
                                  const std::vector<sweep::DirectrixParams>& selections);
  void commit_pattern(PreparedPattern prepared, std::vector<sweep::InsertionResult>& insertions) noexcept;
  void move_vertex(subdiv::Surface& current, int32_t vertex, const mesh::Point3& position);
  // Appends a character line: solved on `current` as it stands, its moved
  // vertices applied in one step (every index kept, the refined levels
  // updated where they depend on them) and recorded as one entry with its
  // parameters. A regeneration applies it again: solved when the edit
  // reaches what its last solve read, else the recorded result re-applied
  // (charline_record.h). A line
  // that does not fit throws the solver's Error naming the field
  // (model::solve_charline) and changes nothing.
  charline::FeatureReport apply_character_line(subdiv::Surface& current, const bspline_model::CharlineParams& params);
  void set_edge_crease(subdiv::Surface& current, int32_t v0, int32_t v1, double sharpness);
  void set_vertex_crease(subdiv::Surface& current, int32_t vertex, double sharpness);

  // Editing the history. set_params takes the directrix as indices of the
  // control mesh just before entry `index`; when the edited feature itself
  // does not fit, nothing changes and its diagnostics come back. An edit
  // that keeps the feature's topology (its scale, its section's shape) and
  // whose feature no later entry reads (a later character line: whose
  // record still holds with the new positions) is rebuilt locally, in
  // O(size of the feature): only the positions of the vertices it added change.
  std::vector<sweep::Diagnostic> set_params(subdiv::Surface& current, std::size_t index,
                                            const sweep::FeatureParams& params);
  // Replaces the parameters of character-line entry `index` and regenerates
  // from it (the line is solved again on the surface before it). When the
  // edited line itself does not fit, nothing changes and its diagnostics
  // come back; later entries that no longer fit are marked failed.
  std::vector<sweep::Diagnostic> set_charline_params(subdiv::Surface& current, std::size_t index,
                                                     const bspline_model::CharlineParams& params);
  void set_suppressed(subdiv::Surface& current, std::size_t index, bool suppressed);
  void remove(subdiv::Surface& current, std::size_t index);
  // Refused (Error(invalid_argument) naming `to`) when an entry that is
  // active now would fail after the move.
  void reorder(subdiv::Surface& current, std::size_t from, std::size_t to);

  // Throw Error(out_of_range) naming `surface` when there is nothing to undo/redo.
  void undo(subdiv::Surface& current);
  void redo(subdiv::Surface& current);
  std::size_t undo_count() const { return undo_.size(); }
  std::size_t redo_count() const { return redo_.size(); }
  // Whether the last successful set_params was rebuilt locally (else: regenerated).
  bool last_edit_local() const { return last_edit_local_; }
  // Whether the last undo, redo, suppression or deletion was carried out in
  // place, in O(size of its step), without a regeneration: the undo and
  // redo of a local rebuild, and any of them that changes the last entry
  // alone (its insertion undone or redone, its suppression, ...) where at
  // most one of its two forms is applied (not a crease edit, nor a sweep
  // inserted through a finer level or as a pattern member).
  bool last_change_in_place() const { return last_change_in_place_; }
  // The last regeneration (committed or not): the entry it started from and
  // how many entries it re-applied (those before the start were not).
  std::size_t last_regeneration_start() const { return last_start_; }
  std::size_t last_reapplied() const { return last_reapplied_; }
  // Of the active character lines the last regeneration or local rebuild
  // applied: how many were solved, and how many re-applied the result of
  // their last solve (everything it read was as it had been).
  std::size_t last_charline_solves() const { return last_charline_solves_; }
  std::size_t last_charline_reuses() const { return last_charline_reuses_; }
  // The entry the kept checkpoint stands before (0 when there is none: the base).
  std::size_t checkpoint_index() const { return checkpoint_ ? checkpoint_->index : 0; }

  // A model from its stored parts (a model file): regenerates `entries` on
  // `base` and returns the surface they make. Ids must be unique and below next_id.
  static FeatureModel rebuild(std::shared_ptr<const subdiv::Surface> base, std::vector<Entry> entries,
                              int32_t next_id, std::unique_ptr<subdiv::Surface>& surface);

 private:
  struct Step {
    enum class Kind { insert, replace, remove, reorder } kind = Kind::insert;
    std::size_t index = 0, to = 0;
    Entry before, after;
  };
  struct PendingDirectrix {
    std::size_t index = 0;
    std::vector<int32_t> vertices;
  };
  // The surface and ids just before entry `index`, as the replay made them
  // (never a surface edited in place, so that starting from it gives the
  // replay's result bit for bit). Valid while entries 0..index-1 stay.
  struct Checkpoint {
    std::size_t index = 0;
    std::shared_ptr<const subdiv::Surface> surface;
    VertexIds ids;
  };
  struct Regenerated {
    std::unique_ptr<subdiv::Surface> surface;
    VertexIds ids;
    std::vector<Entry> entries;
    std::vector<Applied> applied;
    std::size_t first = 0;                    // the first affected entry
    std::shared_ptr<const Checkpoint> checkpoint;  // taken before `first`, when it was not the start
  };

  void reserve_append(std::size_t count);
  void append(Entry entry, Applied applied, Entry undo_copy) noexcept;
  void refresh_ids();
  void set_crease(subdiv::Surface& current, const std::vector<int32_t>& vertices, double sharpness);
  // `entries` equal entries_ before `first`; those are not re-applied.
  Regenerated regenerate(std::vector<Entry> entries, std::size_t first, const PendingDirectrix* pending = nullptr);
  void commit(subdiv::Surface& current, Regenerated regenerated);
  // Regenerates `entries` (the history with entry `index` replaced) from
  // `index` on and commits it as one undo step, unless the replaced entry
  // fails: then nothing changes and its diagnostics are returned.
  std::vector<sweep::Diagnostic> replace_entry(subdiv::Surface& current, std::vector<Entry> entries,
                                               std::size_t index, const PendingDirectrix* pending = nullptr);
  void check_index(std::size_t index, const char* parameter) const;
  Step replacing(std::size_t index, Entry after) const;
  bool rebuild_locally(subdiv::Surface& current, std::size_t index, Entry target, std::vector<Step>& receiving);
  bool step_in_place(subdiv::Surface& current, const Step& step, bool forward, std::vector<Step>& receiving);
  bool last_revertible() const;
  void take_back_last(subdiv::Surface& current);
  bool change_last_in_place(subdiv::Surface& current, bool replaces_last, const Entry* after,
                            std::vector<Step>& receiving);
  std::vector<Entry> stepped(const Step& step, bool forward) const;
  static std::size_t first_affected(const Step& step);

  std::shared_ptr<const subdiv::Surface> base_;  // shared by copies: never changed
  std::vector<Entry> entries_;
  std::vector<Applied> applied_;
  VertexIds ids_;  // of the current surface
  int32_t next_id_ = 1;
  std::vector<Step> undo_, redo_;
  bool last_edit_local_ = false;
  bool last_change_in_place_ = false;
  std::shared_ptr<const Checkpoint> checkpoint_;  // one, before the last regeneration's first affected entry
  std::size_t last_start_ = 0, last_reapplied_ = 0;
  std::size_t last_charline_solves_ = 0, last_charline_reuses_ = 0;
  bool ids_stale_ = false;  // an update of ids_ ran out of memory: rebuilt before next use
};

}  // namespace linea::model
