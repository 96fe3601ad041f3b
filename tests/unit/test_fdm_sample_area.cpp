// Unit tests of fdm::sample_area's interior grid: exactly the grid points the even-odd test keeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/fdm/influence.h"
#include "support/charline_patches.h"

namespace {

using linea::fdm::ParamArea;
using linea::fdm::ParamPoint;

std::vector<ParamPoint> ring(double cu, double cv, double radius, int count) {
  std::vector<ParamPoint> polygon;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * linea::test::kPi * k / count;
    polygon.push_back({cu + radius * std::cos(a), cv + radius * std::sin(a)});
  }
  return polygon;
}

// The interior samples sample_area makes (n x n per knot-span cell, kept
// where inside_area), in its order, followed by its edge samples.
std::vector<ParamPoint> interior_reference(const linea::bspline::BSplineSurface& s,
                                           const ParamArea& area, int n) {
  std::vector<double> b(s.knots_u().knots());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  std::vector<ParamPoint> kept;
  for (std::size_t a = 0; a + 1 < b.size(); ++a) {
    for (std::size_t c = 0; c + 1 < b.size(); ++c) {
      for (int r = 0; r < n; ++r) {
        for (int t = 0; t < n; ++t) {
          const ParamPoint p{b[a] + (b[a + 1] - b[a]) * (r + 0.5) / n,
                             b[c] + (b[c + 1] - b[c]) * (t + 0.5) / n};
          if (linea::fdm::inside_area(area, p)) kept.push_back(p);
        }
      }
    }
  }
  return kept;
}

TEST(FdmSampleArea, InteriorIsTheEvenOddSelectionOfTheGrid) {
  const linea::bspline::BSplineSurface surface = linea::test::flat_patch(20, 3);
  const std::vector<ParamArea> areas{
      {ring(0.5, 0.5, 0.35, 30)},
      {ring(0.3, 0.6, 0.2, 7)},
      // A ring with a hole: two polygons.
      {ring(0.5, 0.5, 0.4, 40), ring(0.5, 0.5, 0.15, 12)},
      // A polygon on the domain's border.
      {{{0.0, 0.0}, {0.6, 0.0}, {0.6, 0.45}, {0.0, 0.3}}},
  };
  for (std::size_t k = 0; k < areas.size(); ++k) {
    const std::vector<ParamPoint> want = interior_reference(surface, areas[k], 4);
    const std::vector<ParamPoint> got = linea::fdm::sample_area(surface, areas[k], 4);
    ASSERT_GE(got.size(), want.size()) << "area " << k;
    ASSERT_GT(want.size(), 20u) << "area " << k;
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_EQ(got[i], want[i]) << "area " << k << " sample " << i;
    }
  }
}

}  // namespace
