// One feature definition inserted at several selections at once (the prototype's "Create pattern").
#include "core/sweep/pattern.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/sweep/checks.h"
#include "core/sweep/directrix_path.h"
#include "core/sweep/feature_builder.h"

namespace linea::sweep {
namespace {

// The faces an insertion replaces (its 1-ring, or the outer rings' faces a
// wide section widens it to), and those it reads (the faces around the corners
// of those: its limit normals' patch and the faces its ends snap onto).
struct Neighbourhood {
  std::vector<int32_t> replaced, read;
};

Neighbourhood neighbourhood(const mesh::ControlMesh& mesh, std::vector<int32_t> replaced) {
  Neighbourhood n;
  for (int32_t f : replaced)
    for (int32_t corner : mesh.face(f))
      for (int32_t g : mesh.vertex_faces(corner)) n.read.push_back(g);
  n.replaced = std::move(replaced);
  return n;
}

// The 1-ring of `path`: what a member that could not be built would have replaced.
std::vector<int32_t> one_ring(const mesh::ControlMesh& mesh, const std::vector<int32_t>& path) {
  std::vector<int32_t> faces;
  for (int32_t v : path)
    if (v >= 0 && static_cast<std::size_t>(v) < mesh.vertex_count())
      for (int32_t f : mesh.vertex_faces(v)) faces.push_back(f);
  return faces;
}

// One member built on the surface as it was before the pattern.
struct Built {
  std::vector<int32_t> path;
  FeatureEdit feature;
  double ms = 0.0;
};

// Plans the members as one edit of the control mesh, so that running out of
// memory anywhere leaves the surface as it was (ControlMesh::replace_region
// changes nothing until it cannot fail). The members were built on the mesh
// before the pattern, which is what each would see when inserted in turn: none
// replaces a face another reads. The new elements are ordered by the slot each
// would take if the members were inserted one after the other, so the surface
// and every member's edit come out exactly as then. That holds while no
// member frees more slots than it fills (nothing moves); otherwise, false and
// nothing done: the caller inserts the members in turn.
bool plan_at_once(const mesh::ControlMesh& mesh, const std::vector<Built>& built, PreparedPattern& prepared) {
  std::size_t vertices = mesh.vertex_count(), faces = mesh.face_count();
  const std::size_t original_vertices = vertices;
  std::vector<mesh::TopologyEdit> edits(built.size());
  for (std::size_t k = 0; k < built.size(); ++k) {
    const mesh::RegionEdit& e = built[k].feature.edit;
    if (e.new_vertices.size() < e.remove_vertices.size() || e.new_faces.size() < e.remove_faces.size()) return false;
    mesh::TopologyEdit& t = edits[k];
    t.vertices_before = vertices;
    t.faces_before = faces;
    t.removed_vertices = e.remove_vertices;
    t.removed_faces = e.remove_faces;
    std::sort(t.removed_vertices.begin(), t.removed_vertices.end());
    std::sort(t.removed_faces.begin(), t.removed_faces.end());
    // As ControlMesh::replace_region places them: the freed slots in order, then the end.
    for (std::size_t i = 0; i < e.new_vertices.size(); ++i)
      t.added_vertices.push_back(i < t.removed_vertices.size() ? t.removed_vertices[i]
                                                               : static_cast<int32_t>(vertices - t.removed_vertices.size() + i));
    for (std::size_t i = 0; i < e.new_faces.size(); ++i)
      t.added_faces.push_back(i < t.removed_faces.size() ? t.removed_faces[i]
                                                         : static_cast<int32_t>(faces - t.removed_faces.size() + i));
    vertices += e.new_vertices.size() - e.remove_vertices.size();
    faces += e.new_faces.size() - e.remove_faces.size();
    t.vertices_after = vertices;
    t.faces_after = faces;
  }
  // Every new element of every member, by the slot it takes.
  struct Element {
    int32_t slot;
    std::size_t member, index;
  };
  std::vector<Element> new_vertices, new_faces;
  for (std::size_t k = 0; k < built.size(); ++k) {
    for (std::size_t i = 0; i < edits[k].added_vertices.size(); ++i) new_vertices.push_back({edits[k].added_vertices[i], k, i});
    for (std::size_t i = 0; i < edits[k].added_faces.size(); ++i) new_faces.push_back({edits[k].added_faces[i], k, i});
  }
  auto by_slot = [](const Element& a, const Element& b) { return a.slot < b.slot; };
  std::sort(new_vertices.begin(), new_vertices.end(), by_slot);
  std::sort(new_faces.begin(), new_faces.end(), by_slot);
  std::vector<std::vector<int32_t>> combined_index(built.size());  // member's new vertex i -> combined index
  for (std::size_t k = 0; k < built.size(); ++k) combined_index[k].resize(built[k].feature.edit.new_vertices.size());
  mesh::RegionEdit all;
  for (std::size_t t = 0; t < new_vertices.size(); ++t) {
    const Element& v = new_vertices[t];
    combined_index[v.member][v.index] = static_cast<int32_t>(original_vertices + t);
    all.new_vertices.push_back(built[v.member].feature.edit.new_vertices[v.index]);
  }
  auto rename = [&](std::size_t member, int32_t v) {
    return v < static_cast<int32_t>(original_vertices) ? v : combined_index[member][static_cast<std::size_t>(v) - original_vertices];
  };
  for (const Element& f : new_faces) {
    std::vector<int32_t> loop = built[f.member].feature.edit.new_faces[f.index];
    for (int32_t& v : loop) v = rename(f.member, v);
    all.new_faces.push_back(std::move(loop));
  }
  for (std::size_t k = 0; k < built.size(); ++k) {
    const mesh::RegionEdit& e = built[k].feature.edit;
    all.remove_vertices.insert(all.remove_vertices.end(), e.remove_vertices.begin(), e.remove_vertices.end());
    all.remove_faces.insert(all.remove_faces.end(), e.remove_faces.begin(), e.remove_faces.end());
    for (const auto& c : e.new_creases) all.new_creases.push_back({rename(k, c.v0), rename(k, c.v1), c.sharpness});
  }
  std::vector<InsertionResult> insertions(built.size());
  std::vector<AddedGeometry> added(built.size());
  for (std::size_t k = 0; k < built.size(); ++k) {
    added[k] = added_geometry(built[k].feature.edit, edits[k], original_vertices);  // nothing moves
    insertions[k].edit = std::move(edits[k]);
    insertions[k].influence_faces = built[k].feature.influence_faces;
    insertions[k].directrix = built[k].path;
    insertions[k].insert_ms = built[k].ms;
  }
  prepared.result.insertions = std::move(insertions);
  prepared.added = std::move(added);
  prepared.combined = std::move(all);
  return true;
}

void add_prefixed(std::vector<Diagnostic>& out, std::size_t member, std::vector<Diagnostic> found) {
  for (auto& d : found) {
    d.parameter = "selections[" + std::to_string(member) + "]." + d.parameter;
    out.push_back(std::move(d));
  }
}

// SPEC 2.4 for a pattern: the members go into level k as a pattern of that
// level's mesh (checked and built there, all or nothing), and level k with
// every member becomes the control mesh, refined back. The first member's
// edit replaces the whole control mesh by level k with that member in it;
// each later member's edit is its own, on the mesh the ones before it made,
// so a host applying them in turn gets the surface's mesh.
PreparedPattern prepare_pattern_at_level(const subdiv::Surface& surface, const FeatureParams& params,
                                         const std::vector<DirectrixParams>& selections) {
  const int32_t k = params.insertion_level;
  if (k > subdiv::Surface::max_level) {
    PreparedPattern refused;
    refused.result.diagnostics.push_back({DiagnosticCode::insertion_level_invalid, "insertion_level",
                                          "the insertion level is " + std::to_string(k) +
                                              "; the surface refines to level " +
                                              std::to_string(subdiv::Surface::max_level) + " at most"});
    return refused;
  }
  subdiv::Surface level = level_surface(surface, k);
  FeatureParams at_level = params;
  at_level.insertion_level = 0;
  PreparedPattern prepared = prepare_pattern_insertion(level, at_level, selections);
  if (!prepared.result.diagnostics.empty()) return prepared;
  subdiv::Surface first(level);  // level k with the first member alone, for its edit
  FeatureParams first_member = at_level;
  first_member.directrix = selections.front();
  if (!insert_feature(first, first_member).diagnostics.empty())
    throw Error(Status::internal_error, "pattern: member 0 was valid in the pattern but not alone");
  commit_pattern_insertion(level, prepared);
  prepared.combined = {};
  mesh::TopologyEdit whole;
  prepared.replacement = replace_by_level(surface, k, level.control_mesh(), whole);
  InsertionResult& first_insertion = prepared.result.insertions.front();
  first_insertion.edit = plan_replacement(surface, first.control_mesh());
  prepared.added.front() = added_geometry(first.control_mesh(), first_insertion.edit);
  for (InsertionResult& insertion : prepared.result.insertions) insertion.insertion_level = k;
  return prepared;
}

}  // namespace

PreparedPattern prepare_pattern_insertion(const subdiv::Surface& surface, const FeatureParams& params,
                                          const std::vector<DirectrixParams>& selections) {
  PreparedPattern prepared;
  PatternResult& result = prepared.result;
  if (selections.empty()) {
    result.diagnostics.push_back({DiagnosticCode::directrix_too_short, "selections", "a pattern needs at least one selection"});
    return prepared;
  }
  if (params.insertion_level > 0) return prepare_pattern_at_level(surface, params, selections);
  const mesh::ControlMesh& mesh = surface.control_mesh();
  // Each member is built on the mesh before the pattern; a section wider
  // than its 1-ring widens it ring by ring, as a single insertion does.
  std::vector<Built> built(selections.size());
  std::vector<std::vector<Diagnostic>> found(selections.size());
  std::vector<Neighbourhood> around;
  for (std::size_t k = 0; k < selections.size(); ++k) {
    FeatureParams member = params;
    member.directrix = selections[k];
    found[k] = check_feature(member, mesh);
    bool made = false;
    if (found[k].empty()) {
      const auto start = std::chrono::steady_clock::now();
      try {
        Built& b = built[k];
        b.path = normalise_directrix(member.directrix).vertices;
        b.feature = build_feature_edit(mesh, member, surface.vertex_limit_normals(b.path), RingReach::widened);
        b.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        made = true;
      } catch (const FeatureBuildError& error) {
        found[k].push_back(error.diagnostic());
      }
    }
    around.push_back(neighbourhood(mesh, made ? built[k].feature.edit.remove_faces
                                              : one_ring(mesh, normalise_directrix(selections[k]).vertices)));
  }
  // Members interact when one replaces a face another reads.
  std::unordered_map<int32_t, std::vector<std::size_t>> readers;
  for (std::size_t k = 0; k < selections.size(); ++k)
    for (int32_t f : around[k].read) {
      auto& list = readers[f];
      if (list.empty() || list.back() != k) list.push_back(k);
    }
  for (std::size_t k = 0; k < selections.size(); ++k) {
    bool reported = false;
    for (int32_t f : around[k].replaced) {
      for (std::size_t other : readers[f]) {
        if (other == k || reported) continue;
        found[k].push_back({DiagnosticCode::feature_not_buildable, "directrix",
                            "this member comes too close to selection " + std::to_string(other) +
                                " (inserting it changes face " + std::to_string(f) +
                                ", which the other one stands on); insert them one after the other instead"});
        reported = true;
      }
    }
    add_prefixed(result.diagnostics, k, std::move(found[k]));
  }
  if (!result.diagnostics.empty()) return prepared;
  if (!sweeps_region(params.feature_class) && plan_at_once(mesh, built, prepared))
    return prepared;
  // Otherwise the members go in one after the other, on a copy that the
  // commit moves in (all or nothing; the copy costs O(mesh)). Later selections follow any vertex an earlier
  // insertion moved (features add more than they remove, so in practice none moves).
  auto copy = std::make_unique<subdiv::Surface>(surface);
  std::vector<DirectrixParams> pending = selections;
  for (std::size_t k = 0; k < pending.size(); ++k) {
    FeatureParams member = params;
    member.directrix = pending[k];
    InsertionResult inserted = insert_feature(*copy, member);
    if (!inserted.diagnostics.empty()) {
      throw Error(Status::internal_error, "pattern: member " + std::to_string(k) +
                                              " was valid before the others went in: " +
                                              to_string(inserted.diagnostics.front()));
    }
    std::unordered_map<int32_t, int32_t> moved(inserted.edit.moved_vertices.begin(),
                                               inserted.edit.moved_vertices.end());
    for (std::size_t later = k + 1; later < pending.size() && !moved.empty(); ++later)
      for (int32_t& v : pending[later].vertices)
        if (moved.count(v)) v = moved[v];
    result.insertions.push_back(std::move(inserted));
  }
  for (const InsertionResult& inserted : result.insertions)
    prepared.added.push_back(added_geometry(copy->control_mesh(), inserted.edit));
  prepared.replacement = std::move(copy);
  return prepared;
}

void commit_pattern_insertion(subdiv::Surface& surface, PreparedPattern& prepared) {
  if (prepared.replacement) {
    surface = std::move(*prepared.replacement);
    prepared.replacement.reset();
  } else {
    surface.replace_region(prepared.combined);  // throws only before its first change
  }
}

PatternResult insert_pattern(subdiv::Surface& surface, const FeatureParams& params,
                             const std::vector<DirectrixParams>& selections) {
  PreparedPattern prepared = prepare_pattern_insertion(surface, params, selections);
  if (prepared.result.diagnostics.empty()) commit_pattern_insertion(surface, prepared);
  return std::move(prepared.result);
}

}  // namespace linea::sweep
