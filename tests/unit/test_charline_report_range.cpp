// Unit test of the report's Gaussian-curvature range: the same as evaluating every area sample on its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/bspline/bspline_surface.h"
#include "core/charline/character_line.h"
#include "core/charline/feature.h"
#include "core/fdm/influence.h"
#include "support/charline_patches.h"

namespace {

using namespace linea::charline;

// The report shares bases along grid rows and columns and sums over u along
// a row; every sample evaluated from scratch gives the same range bit for bit.
TEST(CharlineReportRange, EqualsTheRangeOfSeparateEvaluations) {
  for (const int degree : {3, 5}) {
    CharacterLineFeature feature;
    TargetLine target;
    target.target.points = {{0.3, 0.35, 0.05}, {0.7, 0.6, 0.05}};
    target.count = 8;
    feature.targets.push_back(target);
    feature.limiting.line = linea::test::circle(0.5, 0.5, 0.35, 30);
    feature.limiting.count = 30;
    const CharacterLineResult r =
        apply_character_line(linea::test::flat_patch(16, degree), feature);
    double k_min = std::numeric_limits<double>::infinity();
    double k_max = -k_min;
    int samples = 0;
    for (const linea::fdm::ParamPoint& uv : linea::fdm::sample_area(r.surface, r.plan.area, 4)) {
      const std::optional<double> k = r.surface.try_gaussian(uv[0], uv[1]);
      if (!k) continue;
      k_min = std::min(k_min, *k);
      k_max = std::max(k_max, *k);
      ++samples;
    }
    EXPECT_GT(samples, 1000);
    EXPECT_LT(k_min, 0.0);  // saddles beside the ridge
    EXPECT_EQ(r.report.gaussian_min, k_min) << "degree " << degree;
    EXPECT_EQ(r.report.gaussian_max, k_max) << "degree " << degree;
  }
}

}  // namespace
