// Stable names of the sweep diagnostic codes.
#include "core/sweep/diagnostic.h"

namespace linea::sweep {
namespace {

// all_diagnostic_codes must list every code once, in numeric order.
constexpr bool codes_are_dense() {
  for (std::size_t i = 0; i < all_diagnostic_codes.size(); ++i)
    if (static_cast<std::size_t>(all_diagnostic_codes[i]) != i) return false;
  return true;
}
static_assert(codes_are_dense(), "all_diagnostic_codes is out of step with DiagnosticCode");

}  // namespace

const char* code_name(DiagnosticCode code) {
  switch (code) {
    case DiagnosticCode::negative_scale:
      return "negative_scale";
    case DiagnosticCode::monotone_equal_factors:
      return "monotone_equal_factors";
    case DiagnosticCode::monotone_closed_directrix:
      return "monotone_closed_directrix";
    case DiagnosticCode::mixed_maximum_at_end:
      return "mixed_maximum_at_end";
    case DiagnosticCode::mixed_closed_mismatch:
      return "mixed_closed_mismatch";
    case DiagnosticCode::mixed_discontinuous:
      return "mixed_discontinuous";
    case DiagnosticCode::portions_missing:
      return "portions_missing";
    case DiagnosticCode::portions_unordered:
      return "portions_unordered";
    case DiagnosticCode::portions_do_not_cover:
      return "portions_do_not_cover";
    case DiagnosticCode::portion_start_not_on_directrix:
      return "portion_start_not_on_directrix";
    case DiagnosticCode::portion_empty:
      return "portion_empty";
    case DiagnosticCode::scale_zero_everywhere:
      return "scale_zero_everywhere";
    case DiagnosticCode::scale_has_no_effect:
      return "scale_has_no_effect";
    case DiagnosticCode::alpha_not_positive:
      return "alpha_not_positive";
    case DiagnosticCode::vanishing_needs_open_directrix:
      return "vanishing_needs_open_directrix";
    case DiagnosticCode::swept_region_needs_open_directrix:
      return "swept_region_needs_open_directrix";
    case DiagnosticCode::section_too_few_points:
      return "section_too_few_points";
    case DiagnosticCode::section_not_planar:
      return "section_not_planar";
    case DiagnosticCode::section_endpoints_coincide:
      return "section_endpoints_coincide";
    case DiagnosticCode::section_not_closed:
      return "section_not_closed";
    case DiagnosticCode::directrix_too_short:
      return "directrix_too_short";
    case DiagnosticCode::directrix_not_connected:
      return "directrix_not_connected";
    case DiagnosticCode::directrix_repeats_vertex:
      return "directrix_repeats_vertex";
    case DiagnosticCode::directrix_on_boundary:
      return "directrix_on_boundary";
    case DiagnosticCode::directrix_vertex_out_of_range:
      return "directrix_vertex_out_of_range";
    case DiagnosticCode::non_finite_value:
      return "non_finite_value";
    case DiagnosticCode::insertion_level_invalid:
      return "insertion_level_invalid";
    case DiagnosticCode::crease_sharpness_negative:
      return "crease_sharpness_negative";
    case DiagnosticCode::section_wider_than_ring:
      return "section_wider_than_ring";
    case DiagnosticCode::feature_not_buildable:
      return "feature_not_buildable";
  }
  return "unknown";
}

std::string to_string(const Diagnostic& diagnostic) {
  return std::string(code_name(diagnostic.code)) + " (" + diagnostic.parameter +
         "): " + diagnostic.message;
}

}  // namespace linea::sweep
