// The checked linea_charline_params and the filled report, shared by the B-spline and subdivision variants.
#pragma once

#include <linea/linea.h>

#include "core/charline/adaptive.h"
#include "core/charline/character_line.h"
#include "core/charline/report.h"

namespace linea::capi {

// The caller's params, checked, as the core's feature and adaptive options.
struct CharlineRequest {
  charline::CharacterLineFeature feature;
  charline::AdaptiveOptions options;
  int max_refinements = 2;
};

// Throws Error(invalid_argument) naming the params field at fault.
CharlineRequest charline_request_of(const linea_charline_params* params);

// The report struct of a core report (struct_size set).
linea_charline_report charline_report_of(const charline::FeatureReport& report);

// Throws unless `report` is NULL or has a plausible struct_size.
void check_charline_report(const linea_charline_report* report);

}  // namespace linea::capi
