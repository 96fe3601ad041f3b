// The stand-in of Maya's MSyntax: the flags of a command (short and long names, argument types) and its objects.
#pragma once

#include <string>
#include <vector>

#include "maya/MStatus.h"

class MSyntax {
 public:
  enum MArgType { kInvalidArgType, kNoArg, kBoolean, kLong, kDouble, kString, kUnsigned,
                  kDistance, kAngle, kTime, kSelectionItem, kLastArgType };
  enum MObjectFormat { kInvalidObjectFormat, kNone, kStringObjects, kSelectionList, kLastObjectFormat };

  // One declared flag, as MArgDatabase reads it.
  struct Flag {
    std::string shortName, longName;
    std::vector<MArgType> argTypes;
    bool multiUse = false;
  };

  MStatus addFlag(const char* shortName, const char* longName, MArgType argType1 = kNoArg,
                  MArgType argType2 = kNoArg, MArgType argType3 = kNoArg, MArgType argType4 = kNoArg,
                  MArgType argType5 = kNoArg, MArgType argType6 = kNoArg);
  MStatus makeFlagMultiUse(const char* flag);
  MStatus setObjectType(MObjectFormat objectFormat, unsigned int minimumObjects = 0);
  void useSelectionAsDefault(bool useSelection) { useSelection_ = useSelection; }

  // Read by MArgDatabase.
  const Flag* findFlag(const std::string& name) const;  // by short or long name, with the '-'
  MObjectFormat objectFormat() const { return objectFormat_; }
  unsigned int minObjects() const { return minObjects_; }
  bool usesSelectionAsDefault() const { return useSelection_; }

 private:
  std::vector<Flag> flags_;
  MObjectFormat objectFormat_ = kNone;
  unsigned int minObjects_ = 0;
  bool useSelection_ = false;
};

// A flag's names as an error shows them: "-k/-scale".
std::string flag_display_name(const MSyntax::Flag& flag);
