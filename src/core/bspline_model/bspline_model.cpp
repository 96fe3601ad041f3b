// The history of a B-spline surface: appending, editing, regenerating from the first affected entry, undo/redo.
#include "core/bspline_model/bspline_model.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/bspline_model/entry_application.h"
#include "core/charline/footprint_check.h"
#include "core/error.h"

namespace linea::bspline_model {

const Entry& BSplineModel::entry(std::size_t index) const {
  check_index(index, "index");
  return entries_[index];
}

const Applied& BSplineModel::applied(std::size_t index) const {
  check_index(index, "index");
  return applied_[index];
}

void BSplineModel::check_index(std::size_t index, const char* parameter) const {
  if (index >= entries_.size())
    throw Error(Status::out_of_range, std::string(parameter) + ": " + std::to_string(index) +
                                          " is not an entry (the history has " +
                                          std::to_string(entries_.size()) + ")");
}

namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Whether two surfaces are the same bit for bit: degrees, knots, net and weights.
bool same_surface(const bspline::BSplineSurface& a, const bspline::BSplineSurface& b) {
  if (a.degree_u() != b.degree_u() || a.degree_v() != b.degree_v() || a.count_u() != b.count_u() ||
      a.count_v() != b.count_v())
    return false;
  if (!same_bits(a.knots_u().knots(), b.knots_u().knots()) || !same_bits(a.knots_v().knots(), b.knots_v().knots()) ||
      !same_bits(a.weights(), b.weights()))
    return false;
  const std::vector<Vec3>& p = a.control_points();
  const std::vector<Vec3>& q = b.control_points();
  return p.size() == q.size() && (p.empty() || std::memcmp(p.data(), q.data(), p.size() * sizeof(Vec3)) == 0);
}

// An active character line as the history last applied it.
struct AppliedLine {
  const Entry* entry;
  const Applied* applied;
  bspline::BSplineSurface before, after;
};

// Whether `line` gives its last result on `now` without a solve: the same
// parameters, and a surface before it that agrees with the one it was
// solved on in everything the solve read (all of it, bit for bit, when
// the footprint is incomplete).
bool reusable(const AppliedLine& line, const Entry& entry, const bspline::BSplineSurface& now) {
  if (entry.suppressed || entry.kind != EntryKind::character_line || !(entry.params == line.entry->params))
    return false;
  if (same_surface(now, line.before)) return true;
  return line.applied->footprint != nullptr && line.applied->change.before_net == nullptr &&
         charline::footprint_holds(*line.applied->footprint, line.before, now);
}

// The line's result on `now`, where reusable() said it holds: `now` with
// the control points the line moved where its solve put them.
bspline::BSplineSurface reapplied(const AppliedLine& line, const bspline::BSplineSurface& now) {
  if (line.applied->change.before_net != nullptr) return line.after;  // the same surface as before
  std::vector<Vec3> points = now.control_points();
  for (int k : line.applied->change.indices)
    points[static_cast<std::size_t>(k)] = line.after.control_points()[static_cast<std::size_t>(k)];
  return now.with_control_points(std::move(points));
}

}  // namespace

// Back to the state before entry `from` by reverting the stored changes of
// the entries after it (last first), then `entries[from..]` applied again.
// A character line whose parameters are as they were and whose surface
// before it agrees with the one it was solved on in everything its solve
// read (its footprint) gets its last result back without a solve, bit for
// bit the same.
BSplineModel::Regenerated BSplineModel::regenerate(const bspline::BSplineSurface& current, std::size_t from,
                                                   std::vector<Entry> entries) const {
  Regenerated r;
  r.surface = std::make_unique<bspline::BSplineSurface>(current);
  std::unordered_map<int32_t, AppliedLine> lines;  // by entry id: the surfaces before and after it
  for (std::size_t k = applied_.size(); k > from; --k) {
    const bool line = entries_[k - 1].kind == EntryKind::character_line && applied_[k - 1].state == EntryState::active;
    std::optional<bspline::BSplineSurface> after;
    if (line) after = *r.surface;
    applied_[k - 1].change.revert(*r.surface);
    if (line) lines.emplace(entries_[k - 1].id, AppliedLine{&entries_[k - 1], &applied_[k - 1], *r.surface, std::move(*after)});
  }
  std::size_t solves = 0, reuses = 0;
  for (std::size_t k = from; k < entries.size(); ++k) {
    Entry& entry = entries[k];  // a control-point move keeps where its point is now
    const auto line = lines.find(entry.id);
    if (line != lines.end() && reusable(line->second, entry, *r.surface)) {
      r.applied.push_back(*line->second.applied);
      *r.surface = reapplied(line->second, *r.surface);
      ++reuses;
      continue;
    }
    r.applied.push_back(apply_or_fail(*r.surface, entry));
    if (entry.kind == EntryKind::character_line && r.applied.back().state == EntryState::active) ++solves;
  }
  last_solves_ = solves;
  last_reuses_ = reuses;
  r.from = from;
  r.entries = std::move(entries);
  return r;
}

void BSplineModel::commit(bspline::BSplineSurface& current, Regenerated r) noexcept {
  // The caller reserved room (commit_step does), so nothing below allocates.
  applied_.erase(applied_.begin() + static_cast<std::ptrdiff_t>(std::min(r.from, applied_.size())), applied_.end());
  for (Applied& a : r.applied) applied_.push_back(std::move(a));
  entries_ = std::move(r.entries);
  current = std::move(*r.surface);
}

void BSplineModel::commit_step(bspline::BSplineSurface& current, Regenerated regenerated, Step step) {
  applied_.reserve(std::max(applied_.size(), regenerated.entries.size()));
  undo_.reserve(undo_.size() + 1);
  commit(current, std::move(regenerated));
  record(std::move(step));
}

void BSplineModel::record(Step step) {
  undo_.push_back(std::move(step));
  redo_.clear();
}

void BSplineModel::append(bspline::BSplineSurface& current, Entry entry) {
  auto base = base_ ? base_ : std::make_shared<const bspline::BSplineSurface>(current);
  bspline::BSplineSurface next = current;
  Applied applied = apply_strictly(next, entry);
  std::vector<Entry> entries = entries_;
  entries.push_back(entry);
  applied_.reserve(applied_.size() + 1);
  undo_.reserve(undo_.size() + 1);
  Step step;
  step.kind = Step::Kind::insert;
  step.index = entries_.size();
  step.after = entry;
  // Nothing below throws.
  base_ = std::move(base);
  applied_.push_back(std::move(applied));
  entries_ = std::move(entries);
  current = std::move(next);
  ++next_id_;
  record(std::move(step));
}

void BSplineModel::apply_charline(bspline::BSplineSurface& current, const CharlineParams& params) {
  Entry entry;
  entry.id = next_id_;
  entry.kind = EntryKind::character_line;
  entry.params = params;
  append(current, std::move(entry));
}

void BSplineModel::move_control_point(bspline::BSplineSurface& current, int32_t i, int32_t j, const Vec3& position) {
  Entry entry;
  entry.id = next_id_;
  entry.kind = EntryKind::control_point_move;
  entry.i = i;
  entry.j = j;
  entry.position = position;
  append(current, std::move(entry));
}

std::vector<sweep::Diagnostic> BSplineModel::set_params(bspline::BSplineSurface& current, std::size_t index,
                                                        const CharlineParams& params) {
  check_index(index, "index");
  if (entries_[index].kind != EntryKind::character_line)
    throw Error(Status::invalid_argument, "index: entry " + std::to_string(index) + " is not a character line");
  check_params(params);
  std::vector<Entry> entries = entries_;
  entries[index].params = params;
  Regenerated r = regenerate(current, index, std::move(entries));
  if (r.applied.front().state == EntryState::failed) return r.applied.front().diagnostics;
  Step step = replacement_of(index, r.entries[index]);
  commit_step(current, std::move(r), std::move(step));
  return {};
}

void BSplineModel::set_suppressed(bspline::BSplineSurface& current, std::size_t index, bool suppressed) {
  check_index(index, "index");
  if (entries_[index].suppressed == suppressed) return;
  std::vector<Entry> entries = entries_;
  entries[index].suppressed = suppressed;
  Regenerated r = regenerate(current, index, std::move(entries));
  Step step = replacement_of(index, r.entries[index]);
  commit_step(current, std::move(r), std::move(step));
}

void BSplineModel::remove(bspline::BSplineSurface& current, std::size_t index) {
  check_index(index, "index");
  std::vector<Entry> entries = entries_;
  entries.erase(entries.begin() + static_cast<std::ptrdiff_t>(index));
  Regenerated r = regenerate(current, index, std::move(entries));
  Step step;
  step.kind = Step::Kind::remove;
  step.index = index;
  step.before = entries_[index];
  commit_step(current, std::move(r), std::move(step));
}

void BSplineModel::reorder(bspline::BSplineSurface& current, std::size_t from, std::size_t to) {
  check_index(from, "from");
  check_index(to, "to");
  if (from == to) return;
  std::vector<Entry> entries = entries_;
  Entry moved = entries[from];
  entries.erase(entries.begin() + static_cast<std::ptrdiff_t>(from));
  entries.insert(entries.begin() + static_cast<std::ptrdiff_t>(to), std::move(moved));
  const std::size_t first = std::min(from, to);
  Regenerated r = regenerate(current, first, std::move(entries));
  std::unordered_map<int32_t, EntryState> now;
  for (std::size_t k = first; k < entries_.size(); ++k) now[entries_[k].id] = applied_[k].state;
  for (std::size_t k = 0; k < r.applied.size(); ++k) {
    const Entry& e = r.entries[first + k];
    if (now[e.id] == EntryState::active && r.applied[k].state == EntryState::failed) {
      const sweep::Diagnostic& d = r.applied[k].diagnostics.front();
      throw Error(Status::invalid_argument, "to: entry " + std::to_string(e.id) +
                                                " (id) would fail after the move: " + d.parameter + ": " + d.message);
    }
  }
  Step step;
  step.kind = Step::Kind::reorder;
  step.index = from;
  step.to = to;
  commit_step(current, std::move(r), std::move(step));
}

BSplineModel::Step BSplineModel::replacement_of(std::size_t index, const Entry& after) const {
  Step step;
  step.kind = Step::Kind::replace;
  step.index = index;
  step.before = entries_[index];
  step.after = after;
  return step;
}

std::vector<Entry> BSplineModel::stepped(const Step& step, bool forward, std::size_t& from) const {
  std::vector<Entry> entries = entries_;
  const auto at = [&](std::size_t k) { return entries.begin() + static_cast<std::ptrdiff_t>(k); };
  switch (step.kind) {
    case Step::Kind::insert:
      if (forward) entries.insert(at(step.index), step.after);
      else entries.erase(at(step.index));
      from = step.index;
      break;
    case Step::Kind::remove:
      if (forward) entries.erase(at(step.index));
      else entries.insert(at(step.index), step.before);
      from = step.index;
      break;
    case Step::Kind::replace:
      entries[step.index] = forward ? step.after : step.before;
      from = step.index;
      break;
    case Step::Kind::reorder: {
      const std::size_t a = forward ? step.index : step.to, b = forward ? step.to : step.index;
      Entry moved = entries[a];
      entries.erase(at(a));
      entries.insert(at(b), std::move(moved));
      from = std::min(a, b);
      break;
    }
  }
  return entries;
}

void BSplineModel::undo(bspline::BSplineSurface& current) {
  if (undo_.empty()) throw Error(Status::out_of_range, "surface: there is nothing to undo");
  std::size_t from = 0;
  std::vector<Entry> entries = stepped(undo_.back(), false, from);
  Regenerated r = regenerate(current, from, std::move(entries));
  applied_.reserve(r.entries.size());
  redo_.reserve(redo_.size() + 1);
  commit(current, std::move(r));
  redo_.push_back(std::move(undo_.back()));
  undo_.pop_back();
}

void BSplineModel::redo(bspline::BSplineSurface& current) {
  if (redo_.empty()) throw Error(Status::out_of_range, "surface: there is nothing to redo");
  std::size_t from = 0;
  std::vector<Entry> entries = stepped(redo_.back(), true, from);
  Regenerated r = regenerate(current, from, std::move(entries));
  applied_.reserve(r.entries.size());
  undo_.reserve(undo_.size() + 1);
  commit(current, std::move(r));
  if (redo_.back().kind == Step::Kind::insert) next_id_ = std::max(next_id_, redo_.back().after.id + 1);
  undo_.push_back(std::move(redo_.back()));
  redo_.pop_back();
}

BSplineModel BSplineModel::rebuild(std::shared_ptr<const bspline::BSplineSurface> base, std::vector<Entry> entries,
                                   int32_t next_id, std::unique_ptr<bspline::BSplineSurface>& surface) {
  BSplineModel model;
  model.next_id_ = next_id;
  if (entries.empty() && next_id == 1) {
    surface = std::make_unique<bspline::BSplineSurface>(*base);
    return model;
  }
  Regenerated r = model.regenerate(*base, 0, std::move(entries));
  model.base_ = std::move(base);
  model.applied_ = std::move(r.applied);
  model.entries_ = std::move(r.entries);
  surface = std::move(r.surface);
  return model;
}

}  // namespace linea::bspline_model
