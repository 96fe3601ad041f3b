// The stand-in Maya: scene, selection, command registry and undo queue.
#include "stand_in_maya.h"

#include <stdexcept>


namespace {
StandInMaya* current_maya = nullptr;
}

StandInMaya::StandInMaya() : previous_(current_maya) { current_maya = this; }

StandInMaya::~StandInMaya() {
  if (uninitialize_) unloadPlugin();
  undoQueue_.clear();
  redoQueue_.clear();
  current_maya = previous_;
}

StandInMaya& StandInMaya::current() {
  if (!current_maya) throw std::logic_error("StandInMaya::current: no stand-in host is running");
  return *current_maya;
}

void StandInMaya::addMesh(const std::string& name, HostMesh mesh) { meshes_[name] = std::move(mesh); }
void StandInMaya::addCurve(const std::string& name, HostCurve curve) { curves_[name] = std::move(curve); }

const HostMesh* StandInMaya::mesh(const std::string& name) const {
  auto found = meshes_.find(name);
  return found == meshes_.end() ? nullptr : &found->second;
}

MDagPath StandInMaya::dagPathOf(const std::string& name) const {
  if (meshes_.count(name)) return MDagPath(name, MFn::kMesh);
  if (curves_.count(name)) return MDagPath(name, MFn::kNurbsCurve);
  return MDagPath();
}

HostMesh* StandInMaya::meshOf(const MDagPath& path) {
  if (path.apiType() != MFn::kMesh) return nullptr;
  auto found = meshes_.find(path.partialPathName());
  return found == meshes_.end() ? nullptr : &found->second;
}

const HostCurve* StandInMaya::curveOf(const MDagPath& path) const {
  if (path.apiType() != MFn::kNurbsCurve) return nullptr;
  auto found = curves_.find(path.partialPathName());
  return found == curves_.end() ? nullptr : &found->second;
}

MStatus StandInMaya::select(const std::vector<std::string>& names) {
  MSelectionList list;
  for (const std::string& name : names) {
    MStatus status = list.add(name);
    if (!status) {
      displayError(status.errorString());
      return status;
    }
  }
  selection_ = list;
  return MS::kSuccess;
}

MStatus StandInMaya::loadPlugin(PluginFunction initializePlugin, PluginFunction uninitializePlugin) {
  MStatus status = initializePlugin(MObject());
  if (status) uninitialize_ = uninitializePlugin;
  return status;
}

MStatus StandInMaya::unloadPlugin() {
  if (!uninitialize_) return MStatus(MS::kFailure, "unloadPlugin: no plug-in is loaded");
  // Maya flushes the undo queue before a plug-in's code goes away.
  undoQueue_.clear();
  redoQueue_.clear();
  MStatus status = uninitialize_(MObject());
  uninitialize_ = nullptr;
  return status;
}

MStatus StandInMaya::registerCommand(const MString& name, MCreatorFunction creator,
                                     MCreateSyntaxFunction syntax) {
  if (!creator) return MStatus(MS::kInvalidParameter, name + ": registerCommand needs a creator");
  if (commands_.count(name)) return MStatus(MS::kFailure, name + ": a command of this name is registered");
  commands_[name] = {creator, syntax};
  return MS::kSuccess;
}

MStatus StandInMaya::deregisterCommand(const MString& name) {
  if (!commands_.erase(name)) return MStatus(MS::kFailure, name + ": no command of this name is registered");
  return MS::kSuccess;
}

MStatus StandInMaya::executeCommand(const std::string& line) {
  MString name;
  MArgList args;
  if (!split_command_line(line, name, args)) {
    MStatus status(MS::kInvalidParameter, "a quote is not closed: " + line);
    displayError(status.errorString());
    return status;
  }
  auto found = commands_.find(name);
  if (found == commands_.end()) {
    MStatus status(MS::kNotFound, "Cannot find procedure \"" + name + "\".");
    displayError(status.errorString());
    return status;
  }
  std::unique_ptr<MPxCommand> command(static_cast<MPxCommand*>(found->second.creator()));
  if (found->second.syntax) command->syntax_ = found->second.syntax();
  result_.clear();
  MStatus status = command->doIt(args);
  if (status && command->isUndoable()) {
    undoQueue_.push_back(std::move(command));
    redoQueue_.clear();
  }
  return status;
}

MStatus StandInMaya::undo() {
  if (undoQueue_.empty()) return MStatus(MS::kFailure, "undo: there are no more commands to undo");
  MStatus status = undoQueue_.back()->undoIt();
  if (!status) return status;
  redoQueue_.push_back(std::move(undoQueue_.back()));
  undoQueue_.pop_back();
  return status;
}

MStatus StandInMaya::redo() {
  if (redoQueue_.empty()) return MStatus(MS::kFailure, "redo: there are no more commands to redo");
  MStatus status = redoQueue_.back()->redoIt();
  if (!status) return status;
  undoQueue_.push_back(std::move(redoQueue_.back()));
  redoQueue_.pop_back();
  return status;
}
