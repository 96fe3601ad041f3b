// Conversion of the C sweep parameters into the core's FeatureParams, with argument checks.
#pragma once

#include <linea/linea.h>

#include "core/sweep/feature_params.h"

namespace linea::capi {

// Throws Error(invalid_argument) naming the field for a bad struct_size, a
// NULL array with a non-zero count, or a value outside an enum. Numbers are
// copied as they are: check_feature reports NaN and out-of-range values.
sweep::FeatureParams to_feature_params(const linea_sweep_params* params);

}  // namespace linea::capi
