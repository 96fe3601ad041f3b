// Applying one history entry to a B-spline surface: a character line solve or a control-point move.
#include "core/bspline_model/entry_application.h"

#include <cmath>
#include <memory>
#include <string>
#include <utility>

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

Applied apply_move(bspline::BSplineSurface& surface, const Entry& entry) {
  if (entry.i < 0 || entry.i >= surface.count_u())
    throw Error(Status::out_of_range, "i: " + std::to_string(entry.i) + " is not a control-point row (the net has " +
                                          std::to_string(surface.count_u()) + " along u)");
  if (entry.j < 0 || entry.j >= surface.count_v())
    throw Error(Status::out_of_range, "j: " + std::to_string(entry.j) + " is not a control-point column (the net has " +
                                          std::to_string(surface.count_v()) + " along v)");
  for (double x : entry.position)
    if (!std::isfinite(x)) throw Error(Status::invalid_argument, "position: must be 3 finite coordinates");
  std::vector<Vec3> points = surface.control_points();
  points[static_cast<std::size_t>(surface.index(entry.i, entry.j))] = entry.position;
  bspline::BSplineSurface moved = surface.with_control_points(std::move(points));
  Applied applied;
  applied.change = NetChange::between(surface, moved);
  surface = std::move(moved);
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

Applied apply_strictly(bspline::BSplineSurface& surface, const Entry& entry) {
  const int32_t count_u = surface.count_u(), count_v = surface.count_v();
  Applied applied;
  if (entry.suppressed) {
    applied.state = EntryState::suppressed;
  } else {
    applied = entry.kind == EntryKind::character_line ? apply_charline(surface, entry) : apply_move(surface, entry);
  }
  applied.count_u = count_u;
  applied.count_v = count_v;
  return applied;
}

Applied apply_or_fail(bspline::BSplineSurface& surface, const Entry& entry) {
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
