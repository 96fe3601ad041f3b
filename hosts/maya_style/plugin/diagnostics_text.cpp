// Naming, for each Linea diagnostic, the lineaSweep flag or selection it comes from.
#include "diagnostics_text.h"

#include <utility>

#include "sweep_syntax.h"

namespace linea_maya {
namespace {

std::string flag(const char* shortName, const char* longName) {
  return std::string("flag ") + shortName + "/" + longName;
}

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace

std::string source_of_parameter(const std::string& parameter, const std::string& sectionName) {
  std::string name = parameter;
  std::string member;
  // A pattern member's diagnostics read "selections[2].k".
  if (starts_with(name, "selections[")) {
    const auto dot = name.find("].");
    if (dot != std::string::npos) {
      member = "pattern member " + name.substr(11, dot - 11) + ", ";
      name = name.substr(dot + 2);
    }
  }
  std::string source;
  if (starts_with(name, "k0, k1")) source = flag(kScaleStartFlag, kScaleStartFlagLong) + " and " + flag(kScaleEndFlag, kScaleEndFlagLong);
  else if (starts_with(name, "k0")) source = flag(kScaleStartFlag, kScaleStartFlagLong);
  else if (starts_with(name, "k1")) source = flag(kScaleEndFlag, kScaleEndFlagLong);
  else if (name == "k") source = flag(kScaleFlag, kScaleFlagLong);
  else if (starts_with(name, "portions")) source = flag(kPortionFlag, kPortionFlagLong);
  else if (starts_with(name, "alpha")) source = flag(kAlphaFlag, kAlphaFlagLong);
  else if (starts_with(name, "insertion_level")) source = flag(kLevelFlag, kLevelFlagLong);
  else if (starts_with(name, "crease_sharpness")) source = flag(kCreaseFlag, kCreaseFlagLong);
  else if (starts_with(name, "scale_")) source = flag(kNoWidthFlag, kNoWidthFlagLong) + " or " + flag(kNoHeightFlag, kNoHeightFlagLong);
  else if (starts_with(name, "feature_class")) source = flag(kTypeFlag, kTypeFlagLong);
  else if (starts_with(name, "behaviour")) source = flag(kBehaviourFlag, kBehaviourFlagLong);
  else if (starts_with(name, "section")) source = "the section curve " + sectionName;
  else if (starts_with(name, "directrix") || starts_with(name, "selections")) source = "the selected edges";
  else if (starts_with(name, "count") || starts_with(name, "transform")) source = flag(kPatternFlag, kPatternFlagLong);
  else return member.empty() ? std::string() : member.substr(0, member.size() - 2);
  return member + source;
}

std::vector<std::string> diagnostic_lines(linea_diagnostics diagnostics, const std::string& sectionName) {
  std::vector<std::string> lines;
  size_t count = 0;
  if (linea_diagnostics_count(diagnostics, &count) != LINEA_OK) return lines;
  for (size_t i = 0; i < count; ++i) {
    int32_t code = 0;
    const char* parameter = "";
    const char* message = "";
    if (linea_diagnostics_get(diagnostics, i, &code, &parameter, &message) != LINEA_OK) continue;
    const std::string source = source_of_parameter(parameter, sectionName);
    lines.push_back(std::string(parameter) + (source.empty() ? "" : " (" + source + ")") + ": " + message + " [" +
                    linea_diagnostic_code_name(code) + "]");
  }
  return lines;
}

}  // namespace linea_maya
