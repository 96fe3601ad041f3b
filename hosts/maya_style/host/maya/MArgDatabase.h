// The stand-in of Maya's MArgDatabase: a command line parsed against an MSyntax, with errors naming the flag.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "maya/MArgList.h"
#include "maya/MSelectionList.h"
#include "maya/MSyntax.h"

class MArgDatabase {
 public:
  MArgDatabase() = default;
  // Parses every word; a failure (unknown flag, missing or malformed value,
  // a single-use flag given twice, an unknown object) is reported through
  // ReturnStatus with a sentence that starts with the flag or object.
  MArgDatabase(const MSyntax& syntax, const MArgList& argList, MStatus* ReturnStatus = nullptr);

  bool isFlagSet(const char* flag, MStatus* ReturnStatus = nullptr) const;
  unsigned int numberOfFlagUses(const char* flag) const;
  unsigned int numberOfFlagsUsed() const;
  // The index'th value of the flag's first use.
  MStatus getFlagArgument(const char* flag, unsigned int index, double& result) const;
  MStatus getFlagArgument(const char* flag, unsigned int index, int& result) const;
  MStatus getFlagArgument(const char* flag, unsigned int index, bool& result) const;
  MStatus getFlagArgument(const char* flag, unsigned int index, MString& result) const;
  // The values of use number i of a multi-use flag.
  MStatus getFlagArgumentList(const char* flag, unsigned int i, MArgList& args) const;
  // The objects of the command line, or the active selection when the
  // syntax uses it as the default and none were given.
  MStatus getObjects(MSelectionList& result) const;

 private:
  MStatus parse(const MArgList& argList);
  const MSyntax::Flag* flagOf(const char* name) const;
  const std::vector<MArgList>* usesOf(const char* name) const;

  MSyntax syntax_;  // a copy: callers pass the temporary MPxCommand::syntax() returns
  std::map<std::string, std::vector<MArgList>> uses_;  // by long name
  MSelectionList objects_;
  bool objectsGiven_ = false;
};
