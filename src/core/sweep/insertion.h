// Inserting a sweep-like feature into a surface: checks, construction, local edit, report.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/mesh/region_edit.h"
#include "core/subdiv/surface.h"
#include "core/sweep/diagnostic.h"
#include "core/sweep/feature_params.h"

namespace linea::sweep {

// How the directrix came to run along edges of the level the feature went into.
enum class DirectrixEmbedding {
  vertex_path,  // given as a vertex path (boss, pocket: the region's own loop)
  snapped,      // a curve snapped onto an edge path within the tolerance
  cut,          // a curve the mesh was cut along (curve_cut.h), in the same edit
  refined,      // a curve snapped at a uniformly refined level (insertion_level says which)
};
// "vertex_path", "snapped", "cut", "refined".
const char* embedding_name(DirectrixEmbedding embedding);

struct InsertionResult {
  std::vector<Diagnostic> diagnostics;  // empty when the feature was inserted
  mesh::TopologyEdit edit;              // what changed in the control mesh
  std::size_t influence_faces = 0;      // faces of the influence area replaced
  // 1: the directrix 1-ring; more: a section wider than every 1-ring tried,
  // its area widened ring by ring at the level it went into (ring_widening.h).
  int32_t influence_rings = 1;
  double insert_ms = 0.0;               // the construction and the edit, nothing else
  // The vertex path the feature was inserted along. After a cut: in the
  // cut mesh, whose t-th new vertex is vertices_before + t (all of them
  // replaced by the feature's columns, so the edit reports none of them).
  std::vector<int32_t> directrix;
  // Boss, pocket: the edge loop the closed section snapped onto, in indices
  // before the edit (the directrix above stays empty for them).
  std::vector<int32_t> section_loop;
  // The level the feature went into: the one asked for, a coarser one when
  // the section was too wide for the asked level's 1-ring, or a finer one
  // when the directrix curve followed no edge path of the asked level.
  int32_t insertion_level = 0;
  DirectrixEmbedding embedding = DirectrixEmbedding::vertex_path;
  // An insertion into the control mesh (not through a finer level): what its
  // region edit replaced, so that it can be reverted in place (set by the commit).
  std::shared_ptr<const mesh::RegionRestore> restore;
};

// A directrix curve that does not snap at the insertion level k is tried at
// levels k+1, k+2, ... up to this many levels finer, ...
inline constexpr int32_t max_curve_refinement_levels = 3;
// ... never beyond subdiv::Surface::max_level, and never at a level with more
// faces than this (the size of the largest mesh Linea's insertion benchmark
// edits), unless the surface is already refined to that level.
inline constexpr std::size_t max_curve_refinement_faces = std::size_t{1} << 20;

// Checks every parameter (all failures at once), builds the feature and
// applies it as one local edit of the control mesh. On any diagnostic the
// surface is left exactly as it was. Insertion level 0 (or -1, the default)
// puts the feature into the control mesh as a local edit. Level k >= 1
// inserts it into level k of the refined surface: that mesh, with the
// feature, becomes the control mesh (the edit replaces every vertex and
// face), directrix indices and curve snapping refer to level k, and a
// surface that was refined to n > k is refined to n - k again. When the
// section is too wide for level k's 1-ring, the feature goes into the finest
// coarser level whose ring holds it (the directrix curve snapped there, or
// the vertex path carried down when it runs along the children of that
// level's edges), refined back to the same density; result.insertion_level
// says which. When no level's 1-ring holds it (level 0 included), the
// coarsest level tried widens the feature's area ring by ring, as far as
// the section needs (ring_widening.h; result.influence_rings says how far);
// a section that no ring up to max_influence_rings holds is refused.
// A boss or pocket's closed section is snapped onto an edge loop and the
// region inside it swept along the directrix curve (region_sweep.h).
// A directrix given as a curve (DirectrixParams::snap_curve) is snapped onto
// an edge path first; result.directrix holds the path used. A curve that no
// edge path of level k follows within the tolerance is cut into level k
// (curve_cut.h: the faces it crosses are split along it, and the feature
// inserted along the cut, as one local edit of level k), unless its
// behaviour is mixed. When the cut is refused, the curve is inserted at the
// finer level whose edges do (the whole surface refined uniformly, within the
// limits above), refined back to the density the surface was refined to;
// result.insertion_level says which. The curve's level wins over the
// section's: a section too wide for that level's 1-ring widens into its
// outer rings, or is refused (the coarser levels hold no path along the curve),
// and a mixed behaviour is not refined. A curve that snaps at no level tried is refused naming
// directrix_curve, with the finest level tried and why the cut was refused.
// A section too wide for the ring of the cut at level k >= 1 goes, like a
// section too wide for a snapped path's ring, into the finest coarser level
// whose ring holds it (the curve snapped or cut there) before finer levels
// are tried. result.embedding says which of these embedded the directrix.
InsertionResult insert_feature(subdiv::Surface& surface, const FeatureParams& params);

// Level `level` of `surface` as a surface of its own: that level's mesh
// (creases, corners and holes included) is its control mesh, numbered as
// `surface` numbers the level when it holds it (else as a fresh refinement).
subdiv::Surface level_surface(const subdiv::Surface& surface, int32_t level);
// The surface whose control mesh is `edited` (level `level` of `surface`
// with features in it), made by replacing every vertex and face of
// `surface`'s control mesh (`edit` receives that replacement), and refined
// back to the density `surface` was refined to.
std::unique_ptr<subdiv::Surface> replace_by_level(const subdiv::Surface& surface, int32_t level,
                                                  const mesh::ControlMesh& edited, mesh::TopologyEdit& edit);
// The edit replace_by_level makes, without making the surface.
mesh::TopologyEdit plan_replacement(const subdiv::Surface& surface, const mesh::ControlMesh& edited);

// insert_feature in two steps, for callers that must make their own outputs
// before the surface changes (the C API's handles): prepare_insertion builds
// everything aside and changes nothing; commit_insertion applies it, and
// throws (out of memory) only before its first change, after which nothing
// allocates.
struct PreparedInsertion {
  InsertionResult result;  // the diagnostics, or what the insertion will report (its edit included)
  mesh::RegionEdit region;  // level 0: the local edit the commit applies
  std::unique_ptr<subdiv::Surface> replacement;  // level k: the whole new surface, made aside
  double prepare_ms = 0.0;
  std::string cut_refusal;  // why the curve was not cut into the asked level, when it was not
  bool cut_too_narrow = false;  // ... only because the cut faces' 1-ring is narrower than the section
};
PreparedInsertion prepare_insertion(const subdiv::Surface& surface, const FeatureParams& params);
// `prepared` must hold no diagnostics. Sets prepared.result.insert_ms.
void commit_insertion(subdiv::Surface& surface, PreparedInsertion& prepared);

// The positions and loops of what an insertion adds, in the order of its
// edit (loops in vertex indices after the edit): what a host needs to apply it.
struct AddedGeometry {
  std::vector<mesh::Point3> positions;
  std::vector<std::vector<int32_t>> loops;
};
AddedGeometry added_geometry(const PreparedInsertion& prepared);
// The same from a region edit to a mesh of `vertex_count` vertices and the
// report its application gives (mesh::ControlMesh::plan_region).
AddedGeometry added_geometry(const mesh::RegionEdit& region, const mesh::TopologyEdit& edit,
                             std::size_t vertex_count);
// The same read off the mesh after the edit.
AddedGeometry added_geometry(const mesh::ControlMesh& after, const mesh::TopologyEdit& edit);

}  // namespace linea::sweep
