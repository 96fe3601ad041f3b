// Reading the lineaSweep flags: enum words, the scale behaviour and its factors, the pattern, and their conflicts.
#include "sweep_request.h"

#include <cmath>
#include <sstream>

#include "sweep_syntax.h"

namespace linea_maya {
namespace {

std::string names(const char* shortName, const char* longName) {
  return std::string(shortName) + "/" + longName;
}

MStatus refuse(const std::string& message) { return MStatus(MS::kInvalidParameter, message); }

// "a, b or c" for an error listing the accepted words.
template <std::size_t N>
std::string word_list(const char* const (&words)[N]) {
  std::string list;
  for (std::size_t i = 0; i < N; ++i) list += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(words[i]);
  return list;
}

template <std::size_t N>
int word_index(const char* const (&words)[N], const MString& word) {
  for (std::size_t i = 0; i < N; ++i)
    if (word == words[i]) return static_cast<int>(i);
  return -1;
}

// The words of -type in the order of linea_feature_class.
constexpr const char* kClassWords[] = {"rib", "groove", "bump", "cavity", "boss", "pocket"};
// The words of -behaviour in the order of linea_behaviour.
constexpr const char* kBehaviourWords[] = {"constant", "monotone", "mixed"};
constexpr const char* kPatternWords[] = {"translation", "rotation"};

MStatus read_triple(const MArgDatabase& args, const char* flag, double (&out)[3]) {
  for (unsigned int i = 0; i < 3; ++i) {
    MStatus status = args.getFlagArgument(flag, i, out[i]);
    if (!status) return status;
  }
  return MS::kSuccess;
}

MStatus read_behaviour(const MArgDatabase& args, SweepRequest& r) {
  const bool hasK = args.isFlagSet(kScaleFlag), hasK0 = args.isFlagSet(kScaleStartFlag),
             hasK1 = args.isFlagSet(kScaleEndFlag), hasPortion = args.isFlagSet(kPortionFlag);
  const std::string kName = names(kScaleFlag, kScaleFlagLong), k0Name = names(kScaleStartFlag, kScaleStartFlagLong),
                    k1Name = names(kScaleEndFlag, kScaleEndFlagLong), portionName = names(kPortionFlag, kPortionFlagLong);
  std::string why;  // how the behaviour was chosen, for conflict messages
  if (args.isFlagSet(kBehaviourFlag)) {
    MString word;
    args.getFlagArgument(kBehaviourFlag, 0, word);
    const int index = word_index(kBehaviourWords, word);
    if (index < 0)
      return refuse(names(kBehaviourFlag, kBehaviourFlagLong) + ": '" + word + "' is not one of " +
                    word_list(kBehaviourWords));
    r.behaviour = static_cast<linea_behaviour>(index);
    why = "-behaviour " + word;
  } else if (hasPortion) {
    r.behaviour = LINEA_BEHAVIOUR_MIXED;
    why = portionName + " (a mixed scale)";
  } else if (hasK0 || hasK1) {
    r.behaviour = LINEA_BEHAVIOUR_MONOTONE;
    why = (hasK0 ? k0Name : k1Name) + " (a monotone scale)";
  } else {
    r.behaviour = LINEA_BEHAVIOUR_CONSTANT;
  }
  auto conflict = [&](const std::string& flag, const char* uses) {
    return refuse(flag + ": conflicts with " + why + ", which uses " + uses);
  };
  switch (r.behaviour) {
    case LINEA_BEHAVIOUR_CONSTANT:
      if (hasK0) return conflict(k0Name, "-k");
      if (hasK1) return conflict(k1Name, "-k");
      if (hasPortion) return conflict(portionName, "-k");
      break;
    case LINEA_BEHAVIOUR_MONOTONE:
      if (hasK) return conflict(kName, "-k0 and -k1");
      if (hasPortion) return conflict(portionName, "-k0 and -k1");
      if (!hasK0 || !hasK1)
        return refuse((hasK0 ? k1Name : k0Name) + ": a monotone scale needs both -k0 and -k1");
      break;
    case LINEA_BEHAVIOUR_MIXED:
      if (hasK) return conflict(kName, "-portion");
      if (hasK0) return conflict(k0Name, "-portion");
      if (hasK1) return conflict(k1Name, "-portion");
      if (!hasPortion) return refuse(portionName + ": a mixed scale needs at least one -portion");
      break;
  }
  if (hasK) args.getFlagArgument(kScaleFlag, 0, r.k);
  if (hasK0) args.getFlagArgument(kScaleStartFlag, 0, r.k0);
  if (hasK1) args.getFlagArgument(kScaleEndFlag, 0, r.k1);
  for (unsigned int use = 0; use < args.numberOfFlagUses(kPortionFlag); ++use) {
    MArgList values;
    args.getFlagArgumentList(kPortionFlag, use, values);
    linea_portion portion{};
    MStatus status = read_portion(values.asString(0), portion);
    if (!status) return refuse(portionName + " (use " + std::to_string(use + 1) + "): " + status.errorString());
    r.portions.push_back(portion);
  }
  return MS::kSuccess;
}

MStatus read_pattern(const MArgDatabase& args, SweepRequest& r) {
  const std::string patternName = names(kPatternFlag, kPatternFlagLong);
  const std::string stepName = names(kStepFlag, kStepFlagLong), angleName = names(kAngleFlag, kAngleFlagLong),
                    pointName = names(kAxisPointFlag, kAxisPointFlagLong),
                    directionName = names(kAxisDirectionFlag, kAxisDirectionFlagLong);
  const bool hasStep = args.isFlagSet(kStepFlag), hasAngle = args.isFlagSet(kAngleFlag),
             hasPoint = args.isFlagSet(kAxisPointFlag), hasDirection = args.isFlagSet(kAxisDirectionFlag);
  linea_pattern_transform_init(&r.transform);
  if (!args.isFlagSet(kPatternFlag)) {
    for (const auto& [set, name] : {std::pair{hasStep, stepName}, std::pair{hasAngle, angleName},
                                    std::pair{hasPoint, pointName}, std::pair{hasDirection, directionName}})
      if (set) return refuse(name + ": only used with " + patternName);
    return MS::kSuccess;
  }
  MString kind;
  args.getFlagArgument(kPatternFlag, 0, kind);
  args.getFlagArgument(kPatternFlag, 1, r.patternCount);
  const int index = word_index(kPatternWords, kind);
  if (index < 0) return refuse(patternName + ": '" + kind + "' is not one of " + word_list(kPatternWords));
  if (r.patternCount < 1)
    return refuse(patternName + ": " + std::to_string(r.patternCount) + " copies; a pattern has 1 or more");
  r.generatedPattern = true;
  if (index == 0) {
    r.transform.kind = LINEA_PATTERN_TRANSLATION;
    if (hasAngle) return refuse(angleName + ": conflicts with -pattern translation, which uses -step");
    if (hasPoint) return refuse(pointName + ": conflicts with -pattern translation, which uses -step");
    if (hasDirection) return refuse(directionName + ": conflicts with -pattern translation, which uses -step");
    if (!hasStep) return refuse(stepName + ": -pattern translation needs -step x y z");
    return read_triple(args, kStepFlag, r.transform.step);
  }
  r.transform.kind = LINEA_PATTERN_ROTATION;
  if (hasStep) return refuse(stepName + ": conflicts with -pattern rotation, which uses -angle");
  if (!hasAngle) return refuse(angleName + ": -pattern rotation needs -angle (degrees)");
  double degrees = 0.0;
  args.getFlagArgument(kAngleFlag, 0, degrees);
  r.transform.angle = degrees * M_PI / 180.0;  // -angle is in degrees, as Maya's UI angles
  if (hasPoint) {
    MStatus status = read_triple(args, kAxisPointFlag, r.transform.axis_point);
    if (!status) return status;
  }
  if (hasDirection) return read_triple(args, kAxisDirectionFlag, r.transform.axis_direction);
  return MS::kSuccess;
}

}  // namespace

MStatus read_portion(const MString& text, linea_portion& portion) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ':');) parts.push_back(part);
  const char* shape = "write START:constant:K or START:monotone:K0:K1";
  if (parts.size() < 3) return refuse("'" + text + "' has too few fields; " + shape);
  linea_portion p{};
  if (!parse_int_word(parts[0], p.start)) return refuse("'" + parts[0] + "' in '" + text + "' is not a start position (an integer)");
  if (parts[1] == "constant") {
    if (parts.size() != 3) return refuse("'" + text + "': a constant portion has one factor; " + shape);
    p.law = LINEA_PORTION_CONSTANT;
  } else if (parts[1] == "monotone") {
    if (parts.size() != 4) return refuse("'" + text + "': a monotone portion has two factors; " + shape);
    p.law = LINEA_PORTION_MONOTONE;
  } else {
    return refuse("'" + parts[1] + "' in '" + text + "' is not constant or monotone");
  }
  for (std::size_t i = 2; i < parts.size(); ++i) {
    double& factor = i == 2 ? p.k0 : p.k1;
    if (!parse_double_word(parts[i], factor)) return refuse("'" + parts[i] + "' in '" + text + "' is not a number");
  }
  if (p.law == LINEA_PORTION_CONSTANT) p.k1 = p.k0;
  portion = p;
  return MS::kSuccess;
}

MStatus read_sweep_request(const MArgDatabase& args, SweepRequest& request) {
  SweepRequest r;
  if (args.isFlagSet(kTypeFlag)) {
    MString word;
    args.getFlagArgument(kTypeFlag, 0, word);
    const int index = word_index(kClassWords, word);
    if (index < 0)
      return refuse(names(kTypeFlag, kTypeFlagLong) + ": '" + word + "' is not one of " + word_list(kClassWords));
    r.featureClass = static_cast<linea_feature_class>(index);
  }
  MStatus status = read_behaviour(args, r);
  if (!status) return status;
  if (args.isFlagSet(kAlphaFlag)) args.getFlagArgument(kAlphaFlag, 0, r.alpha);
  if (args.isFlagSet(kLevelFlag)) args.getFlagArgument(kLevelFlag, 0, r.level);
  if (args.isFlagSet(kCreaseFlag)) args.getFlagArgument(kCreaseFlag, 0, r.crease);
  if (args.isFlagSet(kClosedFlag)) {
    bool closed = false;
    args.getFlagArgument(kClosedFlag, 0, closed);
    r.closed = closed ? 1 : 0;
  }
  r.scaleWidth = !args.isFlagSet(kNoWidthFlag);
  r.scaleHeight = !args.isFlagSet(kNoHeightFlag);
  status = read_pattern(args, r);
  if (!status) return status;
  request = r;
  return MS::kSuccess;
}

}  // namespace linea_maya
