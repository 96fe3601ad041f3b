// A recorded character line on a control mesh: solved on the surface as it stands, applied as vertex moves.
#include "core/model/charline_entry.h"

#include "core/error.h"
#include "core/model/vertex_move.h"
#include "core/subdiv_charline/subdiv_character_line.h"

namespace linea::model {

CharlineSolution solve_charline(const subdiv::Surface& surface, const bspline_model::CharlineParams& params,
                                subdiv_charline::SolveFootprint* footprint) {
  bspline_model::check_params(params);
  // The B-spline variant's sliding points, tangent-plane law and
  // accuracy-driven counts are not built on limit surfaces: refused by
  // name rather than ignored (an edited or hand-written entry may ask).
  if (params.sliding)
    throw Error(Status::unsupported, "sliding: sliding points are not supported on a subdivision surface");
  if (params.twist_start != 0.0 || params.twist_end != 0.0)
    throw Error(Status::unsupported, "twist_start: the tangent-plane law is not supported on a subdivision surface");
  if (params.target_accuracy > 0.0)
    throw Error(Status::unsupported,
                "target_accuracy: an accuracy-driven count is not supported on a subdivision surface "
                "(give target_points)");
  if (surface.options().scheme != mesh::Scheme::catmull_clark)
    throw Error(Status::unsupported,
                "surface: character lines need a Catmull-Clark surface (this one uses another scheme)");

  const mesh::ControlMesh& mesh = surface.control_mesh();
  const mesh::MeshData data = mesh.to_mesh_data();
  const bspline_model::CharlineSolve solve = bspline_model::solve_of(params);
  subdiv_charline::SubdivCharacterLineResult result =
      subdiv_charline::apply_subdiv_character_line(data, surface.options(), solve.feature, solve.options, footprint);
  CharlineSolution solution;
  for (std::size_t v = 0; v < data.vertex_count(); ++v) {
    const mesh::Point3 p{result.positions[3 * v], result.positions[3 * v + 1], result.positions[3 * v + 2]};
    if (p != mesh.position(static_cast<int32_t>(v))) {
      solution.moved.push_back(static_cast<int32_t>(v));
      solution.positions.push_back(p);
    }
  }
  solution.report = std::move(result.report);
  return solution;
}

void apply_charline_solution(subdiv::Surface& surface, const CharlineSolution& solution) {
  if (solution.moved.empty()) return;
  move_control_vertices(surface, solution.moved, solution.positions);
}

}  // namespace linea::model
