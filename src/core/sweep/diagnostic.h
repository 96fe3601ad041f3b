// A failed consistency check of a sweep feature (SPEC 2.3): a code, the parameter, a sentence.
#pragma once

#include <array>
#include <string>

namespace linea::sweep {

// One value per check. The numeric values are stable (a C ABI enum will mirror
// them): append new codes at the end, never renumber.
enum class DiagnosticCode : int {
  // Scale factors and behaviours (SPEC 2.2, 2.3).
  negative_scale = 0,             // k, k0, k1 or a portion factor < 0
  monotone_equal_factors = 1,     // monotone with k0 == k1
  monotone_closed_directrix = 2,  // monotone needs d(0) != d(1)
  mixed_maximum_at_end = 3,       // mixed on an open d: the maximum is not strictly inside (0, 1)
  mixed_closed_mismatch = 4,      // mixed on a closed d: sf(0) != sf(1)
  mixed_discontinuous = 5,        // a portion does not start where the previous one ends
  portions_missing = 6,           // mixed without any portion
  portions_unordered = 7,         // portion starts not strictly increasing along d
  portions_do_not_cover = 8,      // the first portion does not start at d's first vertex
  portion_start_not_on_directrix = 9,  // a start position outside the directrix
  portion_empty = 10,                  // a portion of an open d starting at its last vertex
  scale_zero_everywhere = 11,          // sf = 0 along the whole directrix: nothing to build
  scale_has_no_effect = 12,            // neither width nor height scaled, yet sf is not 1
  alpha_not_positive = 13,             // the pre-scale alpha <= 0
  // Class rules (SPEC 2.1).
  vanishing_needs_open_directrix = 14,     // bump/cavity on a closed d
  swept_region_needs_open_directrix = 15,  // boss/pocket: d is an open curve in space
  // Section (SPEC 2.3).
  section_too_few_points = 16,      // < 2 distinct points (< 3 for a closed section)
  section_not_planar = 17,          // farther from its best-fit plane than the tolerance
  section_endpoints_coincide = 18,  // an open section whose first and last points coincide
  section_not_closed = 19,          // boss/pocket need a closed section
  // Directrix (SPEC 2.3).
  directrix_too_short = 20,            // < 2 vertices (< 3 when closed)
  directrix_not_connected = 21,        // consecutive vertices not joined by a mesh edge
  directrix_repeats_vertex = 22,       // a vertex visited twice (the closing one aside)
  directrix_on_boundary = 23,          // along a boundary edge or through a boundary vertex
  directrix_vertex_out_of_range = 24,  // a vertex index the mesh does not have
  // Anything else.
  non_finite_value = 25,           // NaN or infinity in any number
  insertion_level_invalid = 26,    // below -1 (-1 means "the default level")
  crease_sharpness_negative = 27,  // feature-boundary crease sharpness < 0
  // Found while building the feature, after the checks passed (SPEC 2.3's
  // footprint rule, and what the construction cannot do yet).
  section_wider_than_ring = 28,    // a face of the directrix's 1-ring would turn over
  feature_not_buildable = 29,      // e.g. no anchor beyond an open end, an unsupported class
};

// The codes only the construction finds; check_feature produces the others.
inline bool is_construction_code(DiagnosticCode code) {
  return code == DiagnosticCode::section_wider_than_ring || code == DiagnosticCode::feature_not_buildable;
}

// Every code, in numeric order (for hosts listing them and for tests).
inline constexpr std::array<DiagnosticCode, 30> all_diagnostic_codes = {
    DiagnosticCode::negative_scale,
    DiagnosticCode::monotone_equal_factors,
    DiagnosticCode::monotone_closed_directrix,
    DiagnosticCode::mixed_maximum_at_end,
    DiagnosticCode::mixed_closed_mismatch,
    DiagnosticCode::mixed_discontinuous,
    DiagnosticCode::portions_missing,
    DiagnosticCode::portions_unordered,
    DiagnosticCode::portions_do_not_cover,
    DiagnosticCode::portion_start_not_on_directrix,
    DiagnosticCode::portion_empty,
    DiagnosticCode::scale_zero_everywhere,
    DiagnosticCode::scale_has_no_effect,
    DiagnosticCode::alpha_not_positive,
    DiagnosticCode::vanishing_needs_open_directrix,
    DiagnosticCode::swept_region_needs_open_directrix,
    DiagnosticCode::section_too_few_points,
    DiagnosticCode::section_not_planar,
    DiagnosticCode::section_endpoints_coincide,
    DiagnosticCode::section_not_closed,
    DiagnosticCode::directrix_too_short,
    DiagnosticCode::directrix_not_connected,
    DiagnosticCode::directrix_repeats_vertex,
    DiagnosticCode::directrix_on_boundary,
    DiagnosticCode::directrix_vertex_out_of_range,
    DiagnosticCode::non_finite_value,
    DiagnosticCode::insertion_level_invalid,
    DiagnosticCode::crease_sharpness_negative,
    DiagnosticCode::section_wider_than_ring,
    DiagnosticCode::feature_not_buildable,
};

// The stable snake_case name hosts and JSON reports print ("negative_scale");
// "unknown" for a value outside the enum.
const char* code_name(DiagnosticCode code);

struct Diagnostic {
  DiagnosticCode code;
  std::string parameter;  // e.g. "k", "k0, k1", "portions[2].start", "section", "directrix[3]"
  std::string message;    // a sentence a stylist understands
};

// "code (parameter): message", for logs and test output.
std::string to_string(const Diagnostic& diagnostic);

}  // namespace linea::sweep
