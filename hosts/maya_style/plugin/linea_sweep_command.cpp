// lineaSweep's doIt / redoIt / undoIt: flags and selection checked, Linea asked, the edit applied to the host mesh.
#include "linea_sweep_command.h"

#include "maya/MArgDatabase.h"
#include "maya/MFnMesh.h"
#include "maya/MGlobal.h"
#include "sweep_insertion.h"
#include "sweep_request.h"
#include "sweep_selection.h"
#include "sweep_syntax.h"

namespace linea_maya {

void* LineaSweepCommand::creator() { return new LineaSweepCommand(); }

MSyntax LineaSweepCommand::newSyntax() { return sweep_syntax(); }

MStatus LineaSweepCommand::fail(const std::vector<std::string>& lines) {
  std::string all;
  for (const std::string& line : lines) {
    MGlobal::displayError(std::string(kName) + ": " + line);
    all += (all.empty() ? "" : "\n") + line;
  }
  return MStatus(MS::kFailure, all);
}

MStatus LineaSweepCommand::doIt(const MArgList& args) {
  MStatus status;
  MArgDatabase database(syntax(), args, &status);
  if (!status) return fail({status.errorString()});
  SweepRequest request;
  status = read_sweep_request(database, request);
  if (!status) return fail({status.errorString()});
  MSelectionList objects;
  database.getObjects(objects);
  SweepSelection selection;
  status = read_sweep_selection(objects, selection);
  if (!status) return fail({status.errorString()});

  const std::string closedFlag = std::string(kClosedFlag) + "/" + kClosedFlagLong;
  for (const VertexPath& path : selection.paths) {
    if (request.closed == 1 && !path.closed)
      return fail({closedFlag + " on: the selection is an open path (from vertex " + std::to_string(path.vertices.front()) +
                   " to " + std::to_string(path.vertices.back()) + "); select a closed edge loop"});
    if (request.closed == 0 && path.closed)
      return fail({closedFlag + " off: the selection is a closed edge loop (through vertex " +
                   std::to_string(path.vertices.front()) + ")"});
  }
  if (request.generatedPattern && selection.paths.size() > 1)
    return fail({std::string(kPatternFlag) + "/" + kPatternFlagLong + ": a generated pattern repeats one path, but the selection holds " +
                 std::to_string(selection.paths.size()) + " separate paths"});

  std::vector<std::string> errors;
  std::vector<MeshEdit> edits;
  CreaseTable creases;
  if (!insert_with_linea(request, selection, edits, creases, errors)) return fail(errors);
  mesh_ = selection.mesh;
  edits_ = std::move(edits);
  creasesAfter_ = std::move(creases);
  inverses_.assign(edits_.size(), MeshEdit());
  status = redoIt();
  if (!status) {
    edits_.clear();
    return status;
  }
  setResult(static_cast<int>(edits_.size()));
  return MS::kSuccess;
}

MStatus LineaSweepCommand::redoIt() {
  MFnMesh mesh(mesh_);
  // Creases go by vertex pairs, which the edit renumbers: clear them while the topology changes.
  creasesBefore_ = host_creases(mesh);
  set_host_creases(mesh, {});
  // Takes back the members already applied, so the mesh is as it was.
  auto take_back = [&](std::size_t applied, const MStatus& why) {
    for (std::size_t j = applied; j-- > 0;) {
      MeshEdit unused;
      apply_mesh_edit(mesh, inverses_[j], unused);
    }
    set_host_creases(mesh, creasesBefore_);
    return fail({mesh_.partialPathName() + ": " + why.errorString()});
  };
  for (std::size_t i = 0; i < edits_.size(); ++i) {
    MStatus status = apply_mesh_edit(mesh, edits_[i], inverses_[i]);
    if (!status) return take_back(i, status);
  }
  MStatus status = set_host_creases(mesh, creasesAfter_);
  if (!status) return take_back(edits_.size(), status);
  return MS::kSuccess;
}

MStatus LineaSweepCommand::undoIt() {
  MFnMesh mesh(mesh_);
  set_host_creases(mesh, {});
  for (std::size_t i = inverses_.size(); i-- > 0;) {
    MeshEdit forward;
    MStatus status = apply_mesh_edit(mesh, inverses_[i], forward);
    if (!status) return fail({mesh_.partialPathName() + ": " + status.errorString()});
  }
  MStatus status = set_host_creases(mesh, creasesBefore_);
  if (!status) return fail({mesh_.partialPathName() + ": " + status.errorString()});
  return MS::kSuccess;
}

}  // namespace linea_maya
