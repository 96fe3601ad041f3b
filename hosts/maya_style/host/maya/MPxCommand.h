// The stand-in of Maya's MPxCommand: the base of a plug-in command, run and kept for undo by the host.
#pragma once

#include "maya/MArgList.h"
#include "maya/MStatus.h"
#include "maya/MSyntax.h"

class MPxCommand {
 public:
  MPxCommand() = default;
  virtual ~MPxCommand() = default;
  MPxCommand(const MPxCommand&) = delete;
  MPxCommand& operator=(const MPxCommand&) = delete;

  virtual MStatus doIt(const MArgList& args) = 0;
  virtual MStatus undoIt() { return MS::kFailure; }
  virtual MStatus redoIt() { return MS::kFailure; }
  virtual bool isUndoable() const { return false; }
  virtual bool hasSyntax() const { return true; }
  // The syntax registered with the command (MFnPlugin::registerCommand).
  MSyntax syntax() const { return syntax_; }

  static void displayError(const MString& theError);
  static void displayWarning(const MString& theWarning);
  static void setResult(const MString& result);
  static void setResult(int result);

 private:
  friend class StandInMaya;
  MSyntax syntax_;
};

using MCreatorFunction = void* (*)();
using MCreateSyntaxFunction = MSyntax (*)();
