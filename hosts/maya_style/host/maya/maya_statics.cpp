// Maya's static calls (MGlobal, MPxCommand's messages, MFnPlugin) routed to the running stand-in host.
#include "maya/MFnPlugin.h"
#include "maya/MGlobal.h"
#include "stand_in_maya.h"


MStatus MGlobal::getActiveSelectionList(MSelectionList& dest) {
  dest = StandInMaya::current().activeSelection();
  return MS::kSuccess;
}
MStatus MGlobal::setActiveSelectionList(const MSelectionList& src) {
  StandInMaya::current().setActiveSelection(src);
  return MS::kSuccess;
}
void MGlobal::displayError(const MString& theError) { StandInMaya::current().displayError(theError); }
void MGlobal::displayWarning(const MString& theWarning) { StandInMaya::current().displayWarning(theWarning); }
void MGlobal::displayInfo(const MString&) {}
MStatus MGlobal::executeCommand(const MString& command) { return StandInMaya::current().executeCommand(command); }

void MPxCommand::displayError(const MString& theError) { MGlobal::displayError(theError); }
void MPxCommand::displayWarning(const MString& theWarning) { MGlobal::displayWarning(theWarning); }
void MPxCommand::setResult(const MString& result) { StandInMaya::current().setResult(result); }
void MPxCommand::setResult(int result) { StandInMaya::current().setResult(std::to_string(result)); }

MFnPlugin::MFnPlugin(MObject&, const char* vendor, const char* version, const char*, MStatus* ReturnStatus)
    : vendor_(vendor ? vendor : ""), version_(version ? version : "") {
  if (ReturnStatus) *ReturnStatus = MS::kSuccess;
}
MStatus MFnPlugin::registerCommand(const MString& commandName, MCreatorFunction creatorFunction,
                                   MCreateSyntaxFunction createSyntaxFunction) {
  return StandInMaya::current().registerCommand(commandName, creatorFunction, createSyntaxFunction);
}
MStatus MFnPlugin::deregisterCommand(const MString& commandName) {
  return StandInMaya::current().deregisterCommand(commandName);
}
