// One feature definition inserted at several selections at once (the prototype's "Create pattern").
#include "core/sweep/pattern.h"

#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/sweep/checks.h"
#include "core/sweep/directrix_path.h"
#include "core/sweep/feature_builder.h"

namespace linea::sweep {
namespace {

// The faces an insertion along `path` replaces (its 1-ring), and those it
// reads (the faces around the corners of those: its limit normals' patch).
struct Neighbourhood {
  std::vector<int32_t> replaced, read;
};

Neighbourhood neighbourhood(const mesh::ControlMesh& mesh, const std::vector<int32_t>& path) {
  Neighbourhood n;
  for (int32_t v : path) {
    if (v < 0 || static_cast<std::size_t>(v) >= mesh.vertex_count()) continue;
    for (int32_t f : mesh.vertex_faces(v)) {
      n.replaced.push_back(f);
      for (int32_t corner : mesh.face(f))
        for (int32_t g : mesh.vertex_faces(corner)) n.read.push_back(g);
    }
  }
  return n;
}

void add_prefixed(std::vector<Diagnostic>& out, std::size_t member, std::vector<Diagnostic> found) {
  for (auto& d : found) {
    d.parameter = "selections[" + std::to_string(member) + "]." + d.parameter;
    out.push_back(std::move(d));
  }
}

}  // namespace

PatternResult insert_pattern(subdiv::Surface& surface, const FeatureParams& params,
                             const std::vector<DirectrixParams>& selections) {
  PatternResult result;
  if (selections.empty()) {
    result.diagnostics.push_back({DiagnosticCode::directrix_too_short, "selections", "a pattern needs at least one selection"});
    return result;
  }
  const mesh::ControlMesh& mesh = surface.control_mesh();
  // Members interact when one replaces a face another reads.
  std::vector<Neighbourhood> around;
  std::unordered_map<int32_t, std::vector<std::size_t>> readers;
  for (std::size_t k = 0; k < selections.size(); ++k) {
    around.push_back(neighbourhood(mesh, normalise_directrix(selections[k]).vertices));
    for (int32_t f : around.back().read) {
      auto& list = readers[f];
      if (list.empty() || list.back() != k) list.push_back(k);
    }
  }
  for (std::size_t k = 0; k < selections.size(); ++k) {
    FeatureParams member = params;
    member.directrix = selections[k];
    std::vector<Diagnostic> found = check_feature(member, mesh);
    if (found.empty()) {
      try {
        const DirectrixPath path = normalise_directrix(member.directrix);
        build_feature_edit(mesh, member, surface.vertex_limit_normals(path.vertices));
      } catch (const FeatureBuildError& error) {
        found.push_back(error.diagnostic());
      }
    }
    bool reported = false;
    for (int32_t f : around[k].replaced) {
      for (std::size_t other : readers[f]) {
        if (other == k || reported) continue;
        found.push_back({DiagnosticCode::feature_not_buildable, "directrix",
                         "this member comes too close to selection " + std::to_string(other) +
                             " (inserting it changes face " + std::to_string(f) +
                             ", which the other one stands on); insert them one after the other instead"});
        reported = true;
      }
    }
    add_prefixed(result.diagnostics, k, std::move(found));
  }
  if (!result.diagnostics.empty()) return result;
  // Later selections follow any vertex an earlier insertion moved (features
  // add more than they remove, so in practice none moves).
  std::vector<DirectrixParams> pending = selections;
  for (std::size_t k = 0; k < pending.size(); ++k) {
    FeatureParams member = params;
    member.directrix = pending[k];
    InsertionResult inserted = insert_feature(surface, member);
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
  return result;
}

}  // namespace linea::sweep
