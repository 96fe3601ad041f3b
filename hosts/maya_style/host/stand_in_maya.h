// The stand-in host playing Maya's part: a scene of meshes and curves, the active selection, the command registry and the undo queue.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "host_shapes.h"
#include "maya/MObject.h"
#include "maya/MPxCommand.h"
#include "maya/MSelectionList.h"

class StandInMaya {
 public:
  using PluginFunction = MStatus (*)(MObject);

  // The newest living StandInMaya is the one Maya's static calls (MGlobal) reach.
  StandInMaya();
  ~StandInMaya();
  StandInMaya(const StandInMaya&) = delete;
  StandInMaya& operator=(const StandInMaya&) = delete;
  static StandInMaya& current();

  // The scene.
  void addMesh(const std::string& name, HostMesh mesh);
  void addCurve(const std::string& name, HostCurve curve);
  const HostMesh* mesh(const std::string& name) const;
  MDagPath dagPathOf(const std::string& name) const;  // invalid when the scene has no such shape
  HostMesh* meshOf(const MDagPath& path);
  const HostCurve* curveOf(const MDagPath& path) const;

  // "select -r a b c": replaces the active selection; on failure it stays as it was.
  MStatus select(const std::vector<std::string>& names);
  const MSelectionList& activeSelection() const { return selection_; }
  void setActiveSelection(const MSelectionList& list) { selection_ = list; }

  // Plug-ins and commands.
  MStatus loadPlugin(PluginFunction initializePlugin, PluginFunction uninitializePlugin);
  MStatus unloadPlugin();
  MStatus registerCommand(const MString& name, MCreatorFunction creator, MCreateSyntaxFunction syntax);
  MStatus deregisterCommand(const MString& name);
  bool hasCommand(const MString& name) const { return commands_.count(name) != 0; }
  // Runs one command line; an undoable command that succeeds joins the undo queue.
  MStatus executeCommand(const std::string& line);
  MStatus undo();
  MStatus redo();
  std::size_t undoQueueLength() const { return undoQueue_.size(); }
  std::size_t redoQueueLength() const { return redoQueue_.size(); }

  // The Script Editor: errors, warnings and the last command's result.
  void displayError(const std::string& message) { errors_.push_back(message); }
  void displayWarning(const std::string& message) { warnings_.push_back(message); }
  const std::vector<std::string>& errors() const { return errors_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  void clearMessages() { errors_.clear(); warnings_.clear(); }
  void setResult(const std::string& result) { result_ = result; }
  const std::string& result() const { return result_; }

 private:
  struct Registered {
    MCreatorFunction creator = nullptr;
    MCreateSyntaxFunction syntax = nullptr;
  };
  std::map<std::string, HostMesh> meshes_;
  std::map<std::string, HostCurve> curves_;
  MSelectionList selection_;
  std::map<std::string, Registered> commands_;
  PluginFunction uninitialize_ = nullptr;
  std::vector<std::unique_ptr<MPxCommand>> undoQueue_, redoQueue_;
  std::vector<std::string> errors_, warnings_;
  std::string result_;
  StandInMaya* previous_ = nullptr;
};
