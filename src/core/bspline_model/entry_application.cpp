// Applying one history entry to a B-spline surface: a character line solve or a control-point move.
#include "core/bspline_model/entry_application.h"

#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "core/bspline/messages.h"
#include "core/bspline_model/knot_window.h"
#include "core/charline/sliding.h"
#include "core/error.h"
#include "core/error_text.h"

namespace linea::bspline_model {
namespace {

Applied apply_charline(bspline::BSplineSurface& surface, const Entry& entry) {
  check_params(entry.params);
  const CharlineSolve solve = solve_of(entry.params);
  auto footprint = std::make_shared<charline::SolveFootprint>(surface);
  const charline::ObservedFootprint observing(footprint.get());
  charline::SlidingResult slid = charline::apply_sliding_character_line(
      surface, solve.feature, solve.options, solve.max_refinements);
  footprint->finish(slid.result.plan.fixed, fdm::BarNetwork(surface.count_u(), surface.count_v(),
                                                             solve.feature.topology, solve.feature.force_density));
  Applied applied;
  applied.footprint = std::move(footprint);
  applied.change = NetChange::between(surface, slid.result.surface);
  applied.report = std::move(slid.result.report);
  surface = std::move(slid.result.surface);
  return applied;
}

// Finds the move's point in the net of `surface` and keeps where it is in
// entry.i, entry.j: by its knot windows, or, for a move that has none yet,
// at (i, j), whose windows it then takes. False when the net has no such point.
bool find_point(const bspline::BSplineSurface& surface, Entry& entry) {
  if (entry.window_u.empty() || entry.window_v.empty()) {
    if (entry.i < 0 || entry.i >= surface.count_u() || entry.j < 0 || entry.j >= surface.count_v()) return false;
    entry.window_u = knot_window(surface.knots_u(), entry.i);
    entry.window_v = knot_window(surface.knots_v(), entry.j);
    return true;
  }
  const int i = point_with_window(surface.knots_u(), entry.window_u);
  const int j = point_with_window(surface.knots_v(), entry.window_v);
  if (i < 0 || j < 0) return false;
  entry.i = i;
  entry.j = j;
  return true;
}

std::string window_text(const std::vector<double>& window) {
  std::string text;
  for (double t : window) text += (text.empty() ? "[" : ", ") + bspline::detail::format_number(t);
  return text + "]";
}

// Why find_point() found nothing, as the core's error.
[[noreturn]] void throw_missing_point(const bspline::BSplineSurface& surface, const Entry& entry) {
  if (entry.window_u.empty() || entry.window_v.empty()) {
    if (entry.i < 0 || entry.i >= surface.count_u())
      throw Error(Status::out_of_range, "i: " + std::to_string(entry.i) + " is not a control-point row (the net has " +
                                            std::to_string(surface.count_u()) + " along u)");
    throw Error(Status::out_of_range, "j: " + std::to_string(entry.j) + " is not a control-point column (the net has " +
                                          std::to_string(surface.count_v()) + " along v)");
  }
  throw Error(Status::invalid_argument,
              "control_point: the point (" + std::to_string(entry.i) + ", " + std::to_string(entry.j) +
                  ") it moved, with knot windows " + window_text(entry.window_u) + " along u and " +
                  window_text(entry.window_v) +
                  " along v, is not in the net before it: an earlier knot insertion replaced it (or the one "
                  "that made it is gone)");
}

Applied apply_move(bspline::BSplineSurface& surface, Entry& entry) {
  Entry found = entry;  // entry changes only when the move applies
  if (!find_point(surface, found)) throw_missing_point(surface, found);
  for (double x : entry.position)
    if (!std::isfinite(x)) throw Error(Status::invalid_argument, "position: must be 3 finite coordinates");
  std::vector<Vec3> points = surface.control_points();
  points[static_cast<std::size_t>(surface.index(found.i, found.j))] = found.position;
  bspline::BSplineSurface moved = surface.with_control_points(std::move(points));
  Applied applied;
  applied.change = NetChange::between(surface, moved);
  surface = std::move(moved);
  entry = std::move(found);
  return applied;
}

// The error's message as a diagnostic of the entry.
sweep::Diagnostic diagnostic_of(const Error& error, const Entry& entry) {
  const std::string text = error.what();
  sweep::Diagnostic d{entry.kind == EntryKind::control_point_move ? sweep::DiagnosticCode::directrix_vertex_out_of_range
                                                                  : sweep::DiagnosticCode::feature_not_buildable,
                      message_parameter(text), message_sentence(text)};
  return d;
}

}  // namespace

Applied apply_strictly(bspline::BSplineSurface& surface, Entry& entry) {
  const int32_t count_u = surface.count_u(), count_v = surface.count_v();
  Applied applied;
  if (entry.suppressed) {
    // A suppressed move still says where its point is now, when it is there.
    if (entry.kind == EntryKind::control_point_move) find_point(surface, entry);
    applied.state = EntryState::suppressed;
  } else {
    applied = entry.kind == EntryKind::character_line ? apply_charline(surface, entry) : apply_move(surface, entry);
  }
  applied.count_u = count_u;
  applied.count_v = count_v;
  return applied;
}

Applied apply_or_fail(bspline::BSplineSurface& surface, Entry& entry) {
  try {
    return apply_strictly(surface, entry);
  } catch (const Error& error) {
    Applied failed;
    failed.state = EntryState::failed;
    failed.diagnostics.push_back(diagnostic_of(error, entry));
    failed.count_u = surface.count_u();
    failed.count_v = surface.count_v();
    return failed;
  }
}

}  // namespace linea::bspline_model
