// Inserting a sweep-like feature into a surface: checks, construction, local edit, report.
#include "core/sweep/insertion.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/error_text.h"
#include "core/sweep/checks.h"
#include "core/sweep/curve_snapping.h"
#include "core/sweep/cut_insertion.h"
#include "core/sweep/directrix_path.h"
#include "core/sweep/feature_builder.h"
#include "core/sweep/region_sweep.h"

namespace linea::sweep {
namespace {

// The edit that makes `mesh` the control mesh of `surface`: every face and
// vertex replaced, creases and holes carried over (corners are set by the caller).
mesh::RegionEdit whole_replacement(const subdiv::Surface& surface, const mesh::MeshData& mesh) {
  mesh::RegionEdit edit;
  const mesh::ControlMesh& old = surface.control_mesh();
  for (int32_t f = 0; f < static_cast<int32_t>(old.face_count()); ++f) edit.remove_faces.push_back(f);
  for (int32_t v = 0; v < static_cast<int32_t>(old.vertex_count()); ++v) edit.remove_vertices.push_back(v);
  const auto base = static_cast<int32_t>(old.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    edit.new_vertices.push_back({mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]});
  std::size_t at = 0;
  for (int32_t size : mesh.face_sizes) {
    std::vector<int32_t> loop(mesh.face_vertices.begin() + static_cast<std::ptrdiff_t>(at),
                              mesh.face_vertices.begin() + static_cast<std::ptrdiff_t>(at + size));
    for (int32_t& v : loop) v += base;
    edit.new_faces.push_back(std::move(loop));
    at += static_cast<std::size_t>(size);
  }
  for (const auto& c : mesh.creases) edit.new_creases.push_back({c.v0 + base, c.v1 + base, c.sharpness});
  edit.new_holes = mesh.holes;
  return edit;
}

double elapsed_ms(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The one diagnostic says the section does not fit the directrix's 1-ring.
bool only_too_wide(const std::vector<Diagnostic>& diagnostics) {
  return diagnostics.size() == 1 && diagnostics.front().code == DiagnosticCode::section_wider_than_ring;
}

// A curve that did not snap, cut into the control mesh (cut_insertion.h);
// false, with the reason in prepared.cut_refusal, when the cut is refused.
bool prepare_cut(const subdiv::Surface& surface, const FeatureParams& params, RingReach reach,
                 PreparedInsertion& prepared) {
  if (params.scaling.behaviour == Behaviour::mixed) {
    prepared.cut_refusal = "a mixed behaviour's portions start at positions of a path the stylist chose";
    return false;
  }
  CutFeature cut = build_cut_feature(surface, params, reach);
  if (!cut.refused.empty()) {
    const Diagnostic& why = cut.refused.front();
    prepared.cut_refusal = why.parameter == "directrix_curve" ? why.message : why.parameter + ": " + why.message;
    prepared.cut_too_narrow = only_too_wide(cut.refused);
    return false;
  }
  InsertionResult& result = prepared.result;
  result.diagnostics.clear();
  result.edit = surface.control_mesh().plan_region(cut.feature.edit);
  result.influence_faces = cut.feature.influence_faces;
  result.influence_rings = cut.feature.influence_rings;
  result.directrix = std::move(cut.directrix);
  result.embedding = DirectrixEmbedding::cut;
  prepared.region = std::move(cut.feature.edit);
  return true;
}

// Level 0: the directrix curve snapped onto the control mesh's edges (or,
// when it snaps onto none and `may_cut`, the mesh cut along it), the checks,
// and the feature built as a local edit of the control mesh, in the 1-ring
// or, when `reach` allows and the 1-ring is too narrow, the outer rings.
PreparedInsertion prepare_in_control_mesh(const subdiv::Surface& surface, const FeatureParams& given,
                                          bool may_cut, RingReach reach) {
  const auto start = std::chrono::steady_clock::now();
  PreparedInsertion prepared;
  InsertionResult& result = prepared.result;
  FeatureParams params = given;
  if (snaps_a_curve(params)) {
    const curves::Polyline curve{params.directrix.snap_curve, params.directrix.closed};
    try {
      const SnappedPath snapped = snap_curve_to_edges(surface.control_mesh(), curve, params.directrix.snap_tolerance);
      params.directrix.vertices = snapped.vertices;
      params.directrix.closed = snapped.closed;
      result.embedding = DirectrixEmbedding::snapped;
    } catch (const Error& error) {
      result.diagnostics.push_back({DiagnosticCode::feature_not_buildable, "directrix_curve",
                                    message_sentence(error.what())});
      const bool malformed = !curve_snapping_problem(curve, params.directrix.snap_tolerance).empty();
      if (may_cut && !malformed && prepare_cut(surface, params, reach, prepared)) prepared.prepare_ms = elapsed_ms(start);
      return prepared;
    }
  }
  result.diagnostics = check_feature(params, surface.control_mesh());
  if (!result.diagnostics.empty()) return prepared;
  try {
    FeatureEdit feature;
    if (sweeps_region(params.feature_class)) {
      SectionRegion region;
      feature = build_region_sweep_edit(surface.control_mesh(), params, region);
      result.section_loop = region.loop;
    } else {
      const DirectrixPath path = normalise_directrix(params.directrix);
      feature = build_feature_edit(surface.control_mesh(), params, surface.vertex_limit_normals(path.vertices), reach);
      result.directrix = path.vertices;
    }
    result.edit = surface.control_mesh().plan_region(feature.edit);
    prepared.region = std::move(feature.edit);
    result.influence_faces = feature.influence_faces;
    result.influence_rings = feature.influence_rings;
  } catch (const FeatureBuildError& error) {
    result.diagnostics.push_back(error.diagnostic());
  }
  prepared.prepare_ms = elapsed_ms(start);
  return prepared;
}

// SPEC 2.4: the feature goes into level k of the refined surface, which
// becomes the surface's control mesh, refined back to the density the caller
// worked at (level n - k of the new control mesh, when it had been refined to n).
// The new surface is made aside (the whole control mesh is replaced anyway, so
// this costs no more): the commit only moves it in.
PreparedInsertion prepare_at_level(const subdiv::Surface& surface, const FeatureParams& params, bool may_cut,
                                   RingReach reach) {
  const int32_t k = params.insertion_level;
  const auto start = std::chrono::steady_clock::now();
  PreparedInsertion prepared;
  InsertionResult& result = prepared.result;
  if (k > subdiv::Surface::max_level) {
    result.diagnostics.push_back({DiagnosticCode::insertion_level_invalid, "insertion_level",
                                  "the insertion level is " + std::to_string(k) + "; the surface refines to level " +
                                      std::to_string(subdiv::Surface::max_level) + " at most"});
    return prepared;
  }
  subdiv::Surface level = level_surface(surface, k);
  FeatureParams at_level = params;
  at_level.insertion_level = 0;
  // Straight into level k's control mesh: the fallbacks to other levels are
  // the caller's (a curve refined again here would land at no level of `surface`).
  PreparedInsertion inner_prepared = prepare_in_control_mesh(level, at_level, may_cut, reach);
  if (!inner_prepared.result.diagnostics.empty()) return inner_prepared;
  commit_insertion(level, inner_prepared);
  InsertionResult& inner = inner_prepared.result;
  prepared.replacement = replace_by_level(surface, k, level.control_mesh(), result.edit);
  result.influence_faces = inner.influence_faces;
  result.influence_rings = inner.influence_rings;
  result.insertion_level = k;
  result.directrix = std::move(inner.directrix);
  result.embedding = inner.embedding;
  result.section_loop = std::move(inner.section_loop);
  prepared.prepare_ms = elapsed_ms(start);
  return prepared;
}

// SPEC 2.7: a section wider than level k's 1-ring goes into the finest
// coarser level whose ring holds it, rather than failing. A directrix curve
// is snapped at each level anew; a vertex path is carried down while it runs
// along the children of the coarser level's edges. A mixed behaviour's
// portions start at positions of the asked level's path, which a coarser
// path does not have: it stays at level k. A curve that did not snap at
// level k and was not cut there only because the cut's ring was too narrow
// goes the same way, snapped or cut at the coarser levels. When no level's
// 1-ring holds the section, the coarsest level tried widens its area ring by
// ring (ring_widening.h); when no ring holds it, its refusal is the
// answer (level k's, when the curve was not cut there for its width: the
// finer levels are the caller's to try).
PreparedInsertion prepare_at_fitting_level(const subdiv::Surface& surface, const FeatureParams& given) {
  PreparedInsertion asked = prepare_at_level(surface, given, true, RingReach::one_ring);
  const bool too_wide = only_too_wide(asked.result.diagnostics) || asked.cut_too_narrow;
  if (!too_wide) return asked;
  const bool curve = snaps_a_curve(given);
  FeatureParams params = given;
  FeatureParams coarsest = given;  // the coarsest level whose 1-ring was too narrow
  // The levels a vertex path is carried down through: the surface's own when
  // it holds them (their numbering is the caller's), else a refined copy.
  std::unique_ptr<subdiv::Surface> refined;
  const bool path = !params.directrix.vertices.empty();
  if (path) {
    const DirectrixPath normal = normalise_directrix(params.directrix);
    params.directrix.vertices = normal.vertices;
    params.directrix.closed = normal.closed;
    if (surface.refined_level() < given.insertion_level) {
      refined = std::make_unique<subdiv::Surface>(surface);
      refined->refine(given.insertion_level);
    }
  }
  const subdiv::Surface& levels = refined ? *refined : surface;
  const int32_t first_coarser = given.scaling.behaviour == Behaviour::mixed ? -1 : given.insertion_level - 1;
  for (int32_t level = first_coarser; level >= 0; --level) {
    if (path) {
      auto coarser = levels.parent_level_path(level + 1, params.directrix.vertices, params.directrix.closed);
      if (!coarser) break;
      params.directrix.vertices = std::move(*coarser);
    }
    params.insertion_level = level;
    PreparedInsertion attempt = prepare_at_level(surface, params, curve, RingReach::one_ring);
    if (attempt.result.diagnostics.empty()) return attempt;
    if (!only_too_wide(attempt.result.diagnostics) && !attempt.cut_too_narrow) break;
    coarsest = params;
  }
  PreparedInsertion widened = prepare_at_level(surface, coarsest, true, RingReach::widened);
  if (widened.result.diagnostics.empty()) return widened;
  if (only_too_wide(widened.result.diagnostics) && !asked.cut_too_narrow) return widened;
  return asked;
}

// A directrix curve that no edge path of the level tried follows within the
// tolerance: a curve without a malformed point or tolerance, refused by snapping alone.
bool curve_did_not_snap(const FeatureParams& params, const std::vector<Diagnostic>& diagnostics) {
  return snaps_a_curve(params) && diagnostics.size() == 1 &&
         diagnostics.front().code == DiagnosticCode::feature_not_buildable &&
         diagnostics.front().parameter == "directrix_curve" &&
         curve_snapping_problem({params.directrix.snap_curve, params.directrix.closed},
                                params.directrix.snap_tolerance)
             .empty();
}

// The faces level `level` of a surface with control mesh `mesh` has: an
// n-gon gives n quads at level 1, and each quad 4 at every further level.
double level_face_estimate(const mesh::ControlMesh& mesh, int32_t level) {
  if (level == 0) return static_cast<double>(mesh.face_count());
  return static_cast<double>(mesh.face_vertex_count()) * std::pow(4.0, level - 1);
}

// The finest level a directrix curve is refined to when it does not snap at
// level `asked`, and why no finer one is (for the refusal's sentence).
struct CurveLevels {
  int32_t finest = 0;
  std::string limit;
};

CurveLevels curve_levels(const subdiv::Surface& surface, int32_t asked) {
  for (int32_t finest = asked;; ++finest) {
    const int32_t next = finest + 1;
    if (next - asked > max_curve_refinement_levels)
      return {finest, std::to_string(max_curve_refinement_levels) + " levels finer than the insertion level are the most tried"};
    if (next > subdiv::Surface::max_level)
      return {finest, "level " + std::to_string(subdiv::Surface::max_level) + " is the last refinement level"};
    const double faces = level_face_estimate(surface.control_mesh(), next);
    if (next > surface.refined_level() && faces > static_cast<double>(max_curve_refinement_faces)) {
      return {finest, "level " + std::to_string(next) + " would have " + std::to_string(static_cast<long long>(faces)) +
                          " faces, more than the " + std::to_string(max_curve_refinement_faces) +
                          " a curve is refined to"};
    }
  }
}

// SPEC 2.7: a directrix curve that no edge path of level k follows within
// the tolerance goes into the first finer level whose edges do (the whole
// surface refined uniformly: level k+j replaces the control mesh, as any
// level-k insertion does), refined back to the density the caller works at.
// The curve's level wins over the section's: a section too wide for the
// 1-ring at that level widens into its outer rings, or is refused there, since the
// coarser levels hold no edge path along the curve. A mixed behaviour's portions start at positions of level
// k's path, which finer paths do not share: it is not refined. `refused` is
// level k's answer, completed with the levels tried when no level takes the curve.
PreparedInsertion prepare_at_finer_level(const subdiv::Surface& surface, const FeatureParams& given,
                                         PreparedInsertion refused) {
  const int32_t asked = std::max(given.insertion_level, 0);
  Diagnostic& reason = refused.result.diagnostics.front();
  const std::string at_asked = " at level " + std::to_string(asked);
  const std::string not_cut =
      refused.cut_refusal.empty() ? "" : "; the mesh was not cut along it either (" + refused.cut_refusal + ")";
  if (given.scaling.behaviour == Behaviour::mixed) {
    reason.message += at_asked +
                      "; finer levels are not tried for a mixed behaviour, whose portions start at positions "
                      "of the insertion level's path" +
                      not_cut;
    return refused;
  }
  const CurveLevels levels = curve_levels(surface, asked);
  FeatureParams params = given;
  for (int32_t level = asked + 1; level <= levels.finest; ++level) {
    params.insertion_level = level;
    PreparedInsertion attempt = prepare_at_level(surface, params, false, RingReach::widened);
    if (attempt.result.diagnostics.empty()) {
      attempt.result.embedding = DirectrixEmbedding::refined;
      return attempt;
    }
    if (!curve_did_not_snap(params, attempt.result.diagnostics)) {
      // The curve snapped here, but the feature does not fit this level.
      for (Diagnostic& d : attempt.result.diagnostics)
        d.message += " (at level " + std::to_string(level) +
                     ", the first level whose edges follow the directrix curve within the tolerance)";
      return attempt;
    }
  }
  if (levels.finest == asked)
    reason.message += at_asked + "; no finer level was tried (" + levels.limit + ")";
  else
    reason.message += at_asked + ", nor at any finer level down to level " + std::to_string(levels.finest) + " (" +
                      levels.limit + ")";
  reason.message += not_cut;
  return refused;
}

}  // namespace

const char* embedding_name(DirectrixEmbedding embedding) {
  switch (embedding) {
    case DirectrixEmbedding::snapped: return "snapped";
    case DirectrixEmbedding::cut: return "cut";
    case DirectrixEmbedding::refined: return "refined";
    case DirectrixEmbedding::vertex_path: break;
  }
  return "vertex_path";
}

subdiv::Surface level_surface(const subdiv::Surface& surface, int32_t level) {
  // A held level keeps the numbering its queries gave the caller (a level
  // updated after a topology edit numbers by slot, not as a fresh refinement).
  if (surface.refined_level() >= level) return subdiv::Surface(surface.level_mesh_data(level, true), surface.options());
  subdiv::Surface refined(surface);
  refined.refine(level);
  return subdiv::Surface(refined.level_mesh_data(level, true), surface.options());
}

std::unique_ptr<subdiv::Surface> replace_by_level(const subdiv::Surface& surface, int32_t level,
                                                  const mesh::ControlMesh& edited, mesh::TopologyEdit& edit) {
  const mesh::MeshData data = edited.to_mesh_data();
  auto next = std::make_unique<subdiv::Surface>(surface.control_mesh().to_mesh_data(), surface.options());
  edit = next->replace_region(whole_replacement(*next, data));
  for (const auto& corner : data.corners)
    next->set_vertex_sharpness(edit.added_vertices[static_cast<std::size_t>(corner.vertex)], corner.sharpness);
  if (surface.refined_level() > level) next->refine(surface.refined_level() - level);
  return next;
}

mesh::TopologyEdit plan_replacement(const subdiv::Surface& surface, const mesh::ControlMesh& edited) {
  return surface.control_mesh().plan_region(whole_replacement(surface, edited.to_mesh_data()));
}

PreparedInsertion prepare_insertion(const subdiv::Surface& surface, const FeatureParams& given) {
  const auto start = std::chrono::steady_clock::now();
  PreparedInsertion prepared = given.insertion_level > 0 ? prepare_at_fitting_level(surface, given)
                                                          : prepare_in_control_mesh(surface, given, true, RingReach::widened);
  if (!curve_did_not_snap(given, prepared.result.diagnostics)) return prepared;
  prepared = prepare_at_finer_level(surface, given, std::move(prepared));
  prepared.prepare_ms = elapsed_ms(start);  // the levels where the curve did not snap included
  return prepared;
}

// A level-0 commit is Surface::replace_region, which checks and allocates
// before its first change and reports what plan_region predicted; its report
// is dropped (the prepared one is the same). A level-k commit is a move.
void commit_insertion(subdiv::Surface& surface, PreparedInsertion& prepared) {
  const auto start = std::chrono::steady_clock::now();
  if (prepared.replacement) {
    surface = std::move(*prepared.replacement);
    prepared.replacement.reset();
  } else {
    auto restore = std::make_shared<mesh::RegionRestore>();
    surface.replace_region(prepared.region, restore.get());
    prepared.result.restore = std::move(restore);
  }
  prepared.result.insert_ms = prepared.prepare_ms + elapsed_ms(start);
}

InsertionResult insert_feature(subdiv::Surface& surface, const FeatureParams& params) {
  PreparedInsertion prepared = prepare_insertion(surface, params);
  if (prepared.result.diagnostics.empty()) commit_insertion(surface, prepared);
  return std::move(prepared.result);
}

AddedGeometry added_geometry(const mesh::RegionEdit& region, const mesh::TopologyEdit& edit,
                             std::size_t vertex_count) {
  AddedGeometry added;
  added.positions = region.new_vertices;
  // A kept vertex that moves (only when an edit frees more slots than it
  // fills) is renamed in every face around it; moves never chain.
  const std::unordered_map<int32_t, int32_t> moved(edit.moved_vertices.begin(), edit.moved_vertices.end());
  const auto first_new = static_cast<int32_t>(vertex_count);
  added.loops.reserve(region.new_faces.size());
  for (const std::vector<int32_t>& face : region.new_faces) {
    std::vector<int32_t> loop;
    loop.reserve(face.size());
    for (int32_t v : face) {
      const int32_t slot = v < first_new ? v : edit.added_vertices[static_cast<std::size_t>(v - first_new)];
      const auto it = moved.find(slot);
      loop.push_back(it == moved.end() ? slot : it->second);
    }
    added.loops.push_back(std::move(loop));
  }
  return added;
}

AddedGeometry added_geometry(const mesh::ControlMesh& after, const mesh::TopologyEdit& edit) {
  AddedGeometry added;
  added.positions.reserve(edit.added_vertices.size());
  for (int32_t v : edit.added_vertices) added.positions.push_back(after.position(v));
  added.loops.reserve(edit.added_faces.size());
  for (int32_t f : edit.added_faces) added.loops.push_back(after.face(f));
  return added;
}

AddedGeometry added_geometry(const PreparedInsertion& prepared) {
  if (prepared.replacement) return added_geometry(prepared.replacement->control_mesh(), prepared.result.edit);
  return added_geometry(prepared.region, prepared.result.edit, prepared.result.edit.vertices_before);
}

}  // namespace linea::sweep
