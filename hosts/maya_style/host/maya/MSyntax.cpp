// MSyntax: declaring flags, refusing names Maya would refuse.
#include "maya/MSyntax.h"

namespace {
bool is_flag_name(const char* name) { return name && name[0] == '-' && name[1] != '\0'; }
}  // namespace

std::string flag_display_name(const MSyntax::Flag& flag) {
  return flag.shortName + "/" + flag.longName;
}

MStatus MSyntax::addFlag(const char* shortName, const char* longName, MArgType argType1,
                         MArgType argType2, MArgType argType3, MArgType argType4,
                         MArgType argType5, MArgType argType6) {
  if (!is_flag_name(shortName) || !is_flag_name(longName))
    return MStatus(MS::kInvalidParameter, "addFlag: flag names start with '-'");
  if (findFlag(shortName) || findFlag(longName))
    return MStatus(MS::kInvalidParameter, std::string("addFlag: ") + shortName + " or " + longName +
                                              " is already a flag");
  Flag flag;
  flag.shortName = shortName;
  flag.longName = longName;
  for (MArgType type : {argType1, argType2, argType3, argType4, argType5, argType6}) {
    if (type == kNoArg) break;
    flag.argTypes.push_back(type);
  }
  flags_.push_back(flag);
  return MS::kSuccess;
}

MStatus MSyntax::makeFlagMultiUse(const char* flag) {
  for (Flag& f : flags_) {
    if (f.shortName == flag || f.longName == flag) {
      f.multiUse = true;
      return MS::kSuccess;
    }
  }
  return MStatus(MS::kInvalidParameter, std::string("makeFlagMultiUse: ") + flag + " is not a flag");
}

MStatus MSyntax::setObjectType(MObjectFormat objectFormat, unsigned int minimumObjects) {
  objectFormat_ = objectFormat;
  minObjects_ = minimumObjects;
  return MS::kSuccess;
}

const MSyntax::Flag* MSyntax::findFlag(const std::string& name) const {
  for (const Flag& f : flags_)
    if (f.shortName == name || f.longName == name) return &f;
  return nullptr;
}
