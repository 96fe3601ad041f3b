// MArgDatabase: the command words split into flags with checked values and objects.
#include "maya/MArgDatabase.h"

#include <cctype>

#include "maya/MGlobal.h"

namespace {

// "-k" and "-scale" are flags; "-1" and "-.5" are values.
bool looks_like_flag(const std::string& word) {
  return word.size() >= 2 && word[0] == '-' && std::isalpha(static_cast<unsigned char>(word[1]));
}

const char* type_sentence(MSyntax::MArgType type) {
  switch (type) {
    case MSyntax::kBoolean: return "on/off, true/false, yes/no or 1/0";
    case MSyntax::kLong:
    case MSyntax::kUnsigned: return "an integer";
    case MSyntax::kDouble:
    case MSyntax::kDistance:
    case MSyntax::kAngle:
    case MSyntax::kTime: return "a number";
    default: return "a word";
  }
}

bool word_fits(MSyntax::MArgType type, const std::string& word) {
  double d = 0.0;
  int i = 0;
  bool b = false;
  switch (type) {
    case MSyntax::kBoolean: return parse_bool_word(word, b);
    case MSyntax::kLong: return parse_int_word(word, i);
    case MSyntax::kUnsigned: return parse_int_word(word, i) && i >= 0;
    case MSyntax::kDouble:
    case MSyntax::kDistance:
    case MSyntax::kAngle:
    case MSyntax::kTime: return parse_double_word(word, d);
    default: return true;
  }
}

std::string count_words(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " value" : " values");
}

}  // namespace

MArgDatabase::MArgDatabase(const MSyntax& syntax, const MArgList& argList, MStatus* ReturnStatus)
    : syntax_(syntax) {
  const MStatus status = parse(argList);
  if (!status) {
    uses_.clear();
    objects_.clear();
  }
  if (ReturnStatus) *ReturnStatus = status;
}

MStatus MArgDatabase::parse(const MArgList& argList) {
  const MSyntax& syntax = syntax_;
  auto fail = [](std::string message) { return MStatus(MS::kInvalidParameter, std::move(message)); };
  std::vector<std::string> objectNames;
  for (unsigned int w = 0; w < argList.length();) {
    const std::string word = argList.asString(w);
    if (!looks_like_flag(word)) {
      objectNames.push_back(word);
      ++w;
      continue;
    }
    const MSyntax::Flag* flag = syntax.findFlag(word);
    if (!flag) return fail(word + ": not a flag of this command");
    std::vector<MArgList>& uses = uses_[flag->longName];
    if (!uses.empty() && !flag->multiUse)
      return fail(flag_display_name(*flag) + ": given more than once; it takes one " +
                  (flag->argTypes.empty() ? "use" : "set of values"));
    ++w;
    MArgList values;
    for (std::size_t a = 0; a < flag->argTypes.size(); ++a, ++w) {
      if (w >= argList.length() || looks_like_flag(argList.asString(w)))
        return fail(flag_display_name(*flag) + ": needs " + count_words(flag->argTypes.size()) +
                    ", but " + (a == 0 ? "none was" : count_words(a) + " were") + " given");
      const std::string value = argList.asString(w);
      if (!word_fits(flag->argTypes[a], value))
        return fail(flag_display_name(*flag) + ": '" + value + "' is not " + type_sentence(flag->argTypes[a]));
      values.addArg(value);
    }
    uses.push_back(values);
  }
  if (!objectNames.empty() && syntax.objectFormat() != MSyntax::kSelectionList &&
      syntax.objectFormat() != MSyntax::kStringObjects)
    return fail(objectNames.front() + ": this command takes no objects");
  for (const std::string& name : objectNames) {
    const MStatus added = objects_.add(name);
    if (!added) return fail(added.errorString());
  }
  objectsGiven_ = !objectNames.empty();
  return MS::kSuccess;
}

const MSyntax::Flag* MArgDatabase::flagOf(const char* name) const {
  return syntax_.findFlag(name);
}

const std::vector<MArgList>* MArgDatabase::usesOf(const char* name) const {
  const MSyntax::Flag* flag = flagOf(name);
  if (!flag) return nullptr;
  auto found = uses_.find(flag->longName);
  return found == uses_.end() ? nullptr : &found->second;
}

bool MArgDatabase::isFlagSet(const char* flag, MStatus* ReturnStatus) const {
  if (ReturnStatus)
    *ReturnStatus = flagOf(flag) ? MStatus(MS::kSuccess)
                                 : MStatus(MS::kInvalidParameter, std::string(flag) + ": not a flag of this command");
  return usesOf(flag) != nullptr;
}

unsigned int MArgDatabase::numberOfFlagUses(const char* flag) const {
  const auto* uses = usesOf(flag);
  return uses ? static_cast<unsigned int>(uses->size()) : 0;
}

unsigned int MArgDatabase::numberOfFlagsUsed() const {
  return static_cast<unsigned int>(uses_.size());
}

MStatus MArgDatabase::getFlagArgumentList(const char* flag, unsigned int i, MArgList& args) const {
  const auto* uses = usesOf(flag);
  if (!uses || i >= uses->size())
    return MStatus(MS::kInvalidParameter, std::string(flag) + ": use " + std::to_string(i) + " was not given");
  args = (*uses)[i];
  return MS::kSuccess;
}

MStatus MArgDatabase::getFlagArgument(const char* flag, unsigned int index, double& result) const {
  MArgList args;
  MStatus status = getFlagArgumentList(flag, 0, args);
  if (!status) return status;
  const double value = args.asDouble(index, &status);
  if (status) result = value;
  return status;
}

MStatus MArgDatabase::getFlagArgument(const char* flag, unsigned int index, int& result) const {
  MArgList args;
  MStatus status = getFlagArgumentList(flag, 0, args);
  if (!status) return status;
  const int value = args.asInt(index, &status);
  if (status) result = value;
  return status;
}

MStatus MArgDatabase::getFlagArgument(const char* flag, unsigned int index, bool& result) const {
  MArgList args;
  MStatus status = getFlagArgumentList(flag, 0, args);
  if (!status) return status;
  const bool value = args.asBool(index, &status);
  if (status) result = value;
  return status;
}

MStatus MArgDatabase::getFlagArgument(const char* flag, unsigned int index, MString& result) const {
  MArgList args;
  MStatus status = getFlagArgumentList(flag, 0, args);
  if (!status) return status;
  const MString value = args.asString(index, &status);
  if (status) result = value;
  return status;
}

MStatus MArgDatabase::getObjects(MSelectionList& result) const {
  if (!objectsGiven_ && syntax_.usesSelectionAsDefault())
    return MGlobal::getActiveSelectionList(result);
  result = objects_;
  return MS::kSuccess;
}
