// A recorded character line on a control mesh: solved on the surface as it stands, applied as vertex moves.
#pragma once

#include <cstdint>
#include <vector>

#include "core/bspline_model/charline_params.h"
#include "core/charline/report.h"
#include "core/mesh/control_mesh.h"
#include "core/subdiv/surface.h"
#include "core/subdiv_charline/solve_footprint.h"

namespace linea::model {

// What solving a character line on a surface gave: the control vertices
// that move (ascending), where they go, and the solve's report.
struct CharlineSolution {
  std::vector<int32_t> moved;
  std::vector<mesh::Point3> positions;
  charline::FeatureReport report;
};

// Solves `params` on the limit surface of `surface` as it stands
// (subdiv_charline::apply_subdiv_character_line). Changes nothing. Throws
// Error naming the field when the line does not fit: the checks of the
// recorded params ("relaxation: ..."), what a subdivision surface does not
// support ("sliding: ...", "twist_start: ...", "target_accuracy: ...",
// "surface: ..." for another scheme), and the solver's ("limiting.line: ...").
// With `footprint`, what the solve read is recorded in it (charline_record.h
// turns it into a record that a later application can reuse).
CharlineSolution solve_charline(const subdiv::Surface& surface, const bspline_model::CharlineParams& params,
                                subdiv_charline::SolveFootprint* footprint = nullptr);

// Its edit for the history is model::moved_vertices_edit of `moved`.

// Moves the solution's vertices (model::move_control_vertices: every index
// stays, the refined levels are kept and updated only where they depend on
// a moved vertex). Throws (out of memory) only before the surface changes.
void apply_charline_solution(subdiv::Surface& surface, const CharlineSolution& solution);

}  // namespace linea::model
