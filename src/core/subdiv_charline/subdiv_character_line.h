// The character-line pipeline on a Catmull-Clark control mesh: plan, network, adaptive solve, report.
#pragma once

#include <vector>

#include "core/charline/adaptive.h"
#include "core/charline/character_line.h"
#include "core/charline/report.h"
#include "core/mesh/mesh_data.h"
#include "core/subdiv/surface_options.h"
#include "core/subdiv_charline/subdiv_plan.h"

namespace linea::subdiv_charline {

// How far the deformed limit surface is from one line, per interval
// between consecutive constraint points (charline::LineDeviation's shape).
charline::LineDeviation measure_subdiv_deviation(const LimitModel& model,
                                                 const LimitProjector& deformed,
                                                 const SubdivLine& line, int samples_per_interval);

struct SubdivCharacterLineResult {
  std::vector<double> positions;  // the deformed control mesh (same topology)
  SubdivPlan plan;                // with the points the adaptive loop added
  std::vector<charline::LineDeviation> deviations;  // per plan line
  charline::FeatureReport report;
};

// The B-spline variant's pipeline (charline::apply_character_line) on the
// limit surface of a control mesh: plan_subdiv_feature, the mesh-edge bar
// network with one MeshEquilibrium (Dl factored once), solve_subdiv, then
// the adaptive loop of SPEC §3.7 — while a line deviates by more than
// epsilon_max x diagonal, a point is added at the worst sample of every
// interval beyond epsilon (no closer than options.min_spacing x 0.25 x the
// mean edge length of the area to its neighbours) and the feature solved again; the best
// state is kept, and the loop stops with success, max_steps or
// no_progress (patience exhausted, no point to add, or a refused solve).
// No knots exist to insert: report.knots_added stays 0. `data` is not
// changed. With `footprint`, what the solve read is recorded in it
// (solve_footprint.h): every closest-point search, on the original surface
// and on each trial of the adaptive loop, the area and the free nodes. Errors: those of plan_subdiv_feature, "limiting.line: ..." when
// the area frees no control vertex or too few for the first solve's
// constraints, "options: ...", and the solver's refusals of the first solve.
SubdivCharacterLineResult apply_subdiv_character_line(const mesh::MeshData& data,
                                                      const subdiv::SurfaceOptions& options,
                                                      const charline::CharacterLineFeature& feature,
                                                      const charline::AdaptiveOptions& adaptive = {},
                                                      SolveFootprint* footprint = nullptr);

}  // namespace linea::subdiv_charline
