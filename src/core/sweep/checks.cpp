// check_feature: runs every parameter group's checks and gathers all diagnostics.
#include "core/sweep/checks.h"

#include <cmath>
#include <locale>
#include <sstream>

#include "core/sweep/checks_detail.h"

namespace linea::sweep {
namespace detail {

std::string number_text(double value) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(6);
  out << value;
  return out.str();
}

std::string indexed(const std::string& name, std::size_t index, const char* field) {
  std::string text = name + "[" + std::to_string(index) + "]";
  if (field != nullptr) text += std::string(".") + field;
  return text;
}

std::string a_class(FeatureClass c) {
  return std::string("a ") + class_name(c);  // no class name starts with a vowel
}

}  // namespace detail

namespace {

// The numbers that belong to no parameter group: level and crease.
void check_insertion(const FeatureParams& params, detail::Diagnostics& out) {
  if (params.insertion_level < -1) {
    out.push_back({DiagnosticCode::insertion_level_invalid, "insertion_level",
                   "the insertion level is " + std::to_string(params.insertion_level) +
                       "; use a level >= 0, or -1 for the default (one below the working level)"});
  }
  if (!std::isfinite(params.crease_sharpness)) {
    out.push_back({DiagnosticCode::non_finite_value, "crease_sharpness",
                   "the crease sharpness is not a number; use 0 for a smooth attachment"});
  } else if (params.crease_sharpness < 0.0) {
    out.push_back({DiagnosticCode::crease_sharpness_negative, "crease_sharpness",
                   "the crease sharpness is " + detail::number_text(params.crease_sharpness) +
                       "; it must be 0 (smooth) or more (sharper)"});
  }
}

}  // namespace

std::vector<Diagnostic> check_feature(const FeatureParams& params, const mesh::ControlMesh& mesh,
                                      const CheckTolerances& tolerances) {
  detail::Diagnostics diagnostics;
  detail::check_section(params, tolerances, diagnostics);
  const detail::DirectrixShape directrix =
      detail::check_directrix(params, mesh, tolerances, diagnostics);
  detail::check_scaling(params, directrix, tolerances, diagnostics);
  check_insertion(params, diagnostics);
  return diagnostics;
}

}  // namespace linea::sweep
