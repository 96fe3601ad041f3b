// The section's checks: finite points, enough distinct points, planarity (open sections), open or
// closed as the class needs.
#include <cmath>
#include <string>

#include "core/curves/polyline.h"
#include "core/sweep/checks_detail.h"

namespace linea::sweep::detail {

void check_section(const FeatureParams& params, const CheckTolerances& tolerances,
                   Diagnostics& out) {
  const SectionParams& section = params.section;
  const std::vector<Vec3>& points = section.points;
  bool finite = true;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!curves::is_finite(points[i])) {
      out.push_back({DiagnosticCode::non_finite_value, indexed("section", i),
                     "point " + std::to_string(i) +
                         " of the section has a coordinate that is not a finite number"});
      finite = false;
    }
  }
  if (!finite) return;  // sizes and planes of such a section mean nothing

  const std::string feature = a_class(params.feature_class);
  const double size = curves::bounding_box_diagonal(points);
  const double same = tolerances.coincidence * size;
  const std::size_t distinct = curves::distinct_point_count(points, same);
  const bool ends_meet =
      points.size() >= 2 && curves::distance(points.front(), points.back()) <= same;

  if (sweeps_region(params.feature_class)) {
    if (distinct < 3) {
      out.push_back({DiagnosticCode::section_too_few_points, "section",
                     feature +
                         " sweeps the region inside its section, which needs at least 3 "
                         "distinct points to enclose one; it has " +
                         std::to_string(distinct)});
    } else if (!section.closed && !ends_meet) {
      out.push_back({DiagnosticCode::section_not_closed, "section",
                     feature +
                         " sweeps the region inside its section, so the section must be "
                         "a closed loop: mark it closed or repeat its first point at the end"});
    }
  } else if (distinct < 2) {
    out.push_back(
        {DiagnosticCode::section_too_few_points, "section",
         "the section needs at least 2 distinct points; it has " + std::to_string(distinct)});
  } else if (section.closed) {
    out.push_back({DiagnosticCode::section_endpoints_coincide, "section",
                   feature + " needs an open section, but the section is marked closed"});
  } else if (ends_meet) {
    out.push_back({DiagnosticCode::section_endpoints_coincide, "section",
                   "the section's first and last points coincide, so it has no width; " + feature +
                       " needs an open section from one side to the other"});
  }

  // A boss or pocket outline lies on the surface, which is rarely flat: only
  // profiles (the open sections) have to be planar.
  if (distinct >= 3 && !sweeps_region(params.feature_class)) {
    const curves::PlaneFit fit = curves::fit_plane(points);
    const double allowed = tolerances.planarity * size;
    if (fit.max_distance > allowed) {
      out.push_back({DiagnosticCode::section_not_planar, "section",
                     "the section is not planar: point " + std::to_string(fit.farthest_point) +
                         " lies " + number_text(fit.max_distance) +
                         " away from the plane that fits it best (at most " + number_text(allowed) +
                         " is allowed)"});
    }
  }
}

}  // namespace linea::sweep::detail
