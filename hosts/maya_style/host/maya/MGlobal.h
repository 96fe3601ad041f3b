// The stand-in of Maya's MGlobal: the active selection, the Script Editor's messages and command execution.
#pragma once

#include "maya/MSelectionList.h"
#include "maya/MStatus.h"

class MGlobal {
 public:
  static MStatus getActiveSelectionList(MSelectionList& dest);
  static MStatus setActiveSelectionList(const MSelectionList& src);
  static void displayError(const MString& theError);
  static void displayWarning(const MString& theWarning);
  static void displayInfo(const MString& theMessage);
  static MStatus executeCommand(const MString& command);
};
