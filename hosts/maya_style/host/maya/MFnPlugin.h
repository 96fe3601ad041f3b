// The stand-in of Maya's MFnPlugin: what a plug-in's initializePlugin uses to register its commands.
#pragma once

#include "maya/MObject.h"
#include "maya/MPxCommand.h"

class MFnPlugin {
 public:
  explicit MFnPlugin(MObject& object, const char* vendor = "Unknown", const char* version = "Unknown",
                     const char* requiredApiVersion = "Any", MStatus* ReturnStatus = nullptr);
  MStatus registerCommand(const MString& commandName, MCreatorFunction creatorFunction,
                          MCreateSyntaxFunction createSyntaxFunction = nullptr);
  MStatus deregisterCommand(const MString& commandName);
  const MString& vendor() const { return vendor_; }

 private:
  MString vendor_, version_;
};
