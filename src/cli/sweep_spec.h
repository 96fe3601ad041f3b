// A sweep-like feature's parameters with owned arrays, lent to a linea_sweep_params for one call.
#pragma once

#include <linea/linea.h>

#include <cstdint>
#include <vector>

namespace linea_cli {

// The scalars start at the library's defaults (linea_sweep_params_init); the
// arrays are owned here, and params() points the struct at them.
struct SweepSpec {
  SweepSpec();

  linea_sweep_params scalars{};         // class, behaviour, k, alpha, ...; pointers unused
  std::vector<double> section_points;   // 3 per point
  std::vector<int32_t> directrix;       // control-mesh vertex path
  std::vector<double> directrix_curve;  // or a curve near the surface, 3 per point
  std::vector<linea_portion> portions;  // mixed behaviour only

  // The scalars with the array fields set; valid while this spec is alive and unchanged.
  linea_sweep_params params() const;
};

}  // namespace linea_cli
