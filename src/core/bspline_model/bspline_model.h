// The history of a B-spline surface: base surface, ordered entries, regeneration, undo and redo.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/bspline_model/history_entry.h"

namespace linea::bspline_model {

// The surface an owner holds is the base surface with every active entry
// applied in order. Recording starts at the first change (the surface as it
// is then becomes the base), so a surface nobody edits costs nothing. Each
// applied entry keeps what it changed (NetChange), so going back to the
// state before entry k undoes the later entries' changes in O(their size);
// changing entry k regenerates from there: later entries are undone, then
// entries k, k + 1, ... are applied again, and one that no longer fits is
// marked failed with its diagnostics and skipped. Every operation builds
// the new state completely before it commits (on a copy of the surface), so
// a refused one changes nothing. Undo steps keep the entries they changed,
// never surfaces.
class BSplineModel {
 public:
  bool recording() const { return base_ != nullptr; }
  std::size_t size() const { return entries_.size(); }
  // Throw Error(out_of_range) naming `index`.
  const Entry& entry(std::size_t index) const;
  const Applied& applied(std::size_t index) const;
  const bspline::BSplineSurface* base() const { return base_.get(); }
  int32_t next_id() const { return next_id_; }

  // Appending. A character line that does not fit throws the core's error
  // (nothing changes); the applied entry (its report) is applied(size() - 1).
  void apply_charline(bspline::BSplineSurface& current, const CharlineParams& params);
  // Throws Error(out_of_range) "i: ..."/"j: ..." or Error(invalid_argument) "position: ...".
  void move_control_point(bspline::BSplineSurface& current, int32_t i, int32_t j, const Vec3& position);

  // Editing the history. When the edited character line itself does not fit,
  // nothing changes and its diagnostics come back (a suppressed entry is
  // accepted as it is and checked when it is restored).
  std::vector<sweep::Diagnostic> set_params(bspline::BSplineSurface& current, std::size_t index,
                                            const CharlineParams& params);
  void set_suppressed(bspline::BSplineSurface& current, std::size_t index, bool suppressed);
  void remove(bspline::BSplineSurface& current, std::size_t index);
  // Refused (Error(invalid_argument) naming `to`) when an entry that is
  // active now would fail after the move.
  void reorder(bspline::BSplineSurface& current, std::size_t from, std::size_t to);

  // Throw Error(out_of_range) naming `surface` when there is nothing to undo/redo.
  void undo(bspline::BSplineSurface& current);
  void redo(bspline::BSplineSurface& current);
  std::size_t undo_count() const { return undo_.size(); }
  std::size_t redo_count() const { return redo_.size(); }
  // Of the active character lines the last regeneration (committed or not)
  // applied: how many were solved, and how many re-applied their last
  // result because the surface before them agreed with the one it was
  // solved on in everything the solve read (charline::footprint_holds).
  std::size_t last_charline_solves() const { return last_solves_; }
  std::size_t last_charline_reuses() const { return last_reuses_; }

  // A model from its stored parts (a model file): applies `entries` to
  // `base` and returns the surface they make in `surface`. Ids must be
  // unique and below next_id.
  static BSplineModel rebuild(std::shared_ptr<const bspline::BSplineSurface> base, std::vector<Entry> entries,
                              int32_t next_id, std::unique_ptr<bspline::BSplineSurface>& surface);

 private:
  struct Step {
    enum class Kind { insert, replace, remove, reorder } kind = Kind::insert;
    std::size_t index = 0, to = 0;
    Entry before, after;
  };
  struct Regenerated {
    std::unique_ptr<bspline::BSplineSurface> surface;
    std::size_t from = 0;
    std::vector<Entry> entries;
    std::vector<Applied> applied;  // of entries[from..]
  };

  Regenerated regenerate(const bspline::BSplineSurface& current, std::size_t from, std::vector<Entry> entries) const;
  void commit(bspline::BSplineSurface& current, Regenerated regenerated) noexcept;
  void append(bspline::BSplineSurface& current, Entry entry);
  // Room for the commit and its undo step, then both (after every check).
  void commit_step(bspline::BSplineSurface& current, Regenerated regenerated, Step step);
  void record(Step step);
  Step replacement_of(std::size_t index, const Entry& after) const;  // entries_[index] becomes `after`
  void check_index(std::size_t index, const char* parameter) const;
  // The entries after `step` is done (forward) or undone, and the first position it touches.
  std::vector<Entry> stepped(const Step& step, bool forward, std::size_t& from) const;

  std::shared_ptr<const bspline::BSplineSurface> base_;  // shared by copies: never changed
  std::vector<Entry> entries_;
  std::vector<Applied> applied_;
  int32_t next_id_ = 1;
  std::vector<Step> undo_, redo_;
  mutable std::size_t last_solves_ = 0, last_reuses_ = 0;  // counters of the const regenerate()
};

}  // namespace linea::bspline_model
