// A sweep-like feature's parameters with owned arrays, lent to a linea_sweep_params for one call.
#include "sweep_spec.h"

#include "surface_handle.h"

namespace linea_cli {

SweepSpec::SweepSpec() {
  check(linea_sweep_params_init(&scalars));
}

linea_sweep_params SweepSpec::params() const {
  linea_sweep_params p = scalars;
  p.section_points = section_points.empty() ? nullptr : section_points.data();
  p.section_point_count = section_points.size() / 3;
  p.directrix = directrix.empty() ? nullptr : directrix.data();
  p.directrix_count = directrix.size();
  p.directrix_curve = directrix_curve.empty() ? nullptr : directrix_curve.data();
  p.directrix_curve_count = directrix_curve.size() / 3;
  p.portions = portions.empty() ? nullptr : portions.data();
  p.portion_count = portions.size();
  return p;
}

}  // namespace linea_cli
