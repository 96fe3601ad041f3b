// Unit test of the span search with a hint: the same span as the search, the same errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/bspline/knot_vector.h"
#include "core/error.h"

namespace {

using linea::bspline::KnotVector;

TEST(KnotSpanHint, EverySpanAndHintGiveTheSearchedSpan) {
  // Uneven knots with a double interior knot (an empty span) for degree 3.
  const KnotVector k(3, {0.0, 0.0, 0.0, 0.0, 0.1, 0.35, 0.35, 0.6, 0.62, 0.9, 1.0, 1.0, 1.0, 1.0});
  std::vector<double> ts(k.knots());
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> any(0.0, 1.0);
  for (int i = 0; i < 200; ++i) ts.push_back(any(rng));
  ts.push_back(std::nextafter(1.0, 0.0));
  int compared = 0;
  for (const double t : ts) {
    const int searched = k.find_span(t);
    for (int hint = -2; hint <= static_cast<int>(k.size()) + 1; ++hint) {
      EXPECT_EQ(k.find_span(t, hint, "t"), searched) << "t " << t << " hint " << hint;
      ++compared;
    }
  }
  EXPECT_GT(compared, 3000);
  // The end of the domain is in the last non-empty span, whatever the hint.
  EXPECT_EQ(k.find_span(1.0, k.control_count(), "t"), k.control_count() - 1);
}

TEST(KnotSpanHint, BadParametersStillThrowNamingThem) {
  const KnotVector k = KnotVector::clamped_uniform(2, 6);
  const int good = k.find_span(0.5);
  for (const double t : {std::numeric_limits<double>::quiet_NaN(), -0.1, 1.5,
                         std::numeric_limits<double>::infinity()}) {
    try {
      (void)k.find_span(t, good, "u");
      ADD_FAILURE() << "no error for " << t;
    } catch (const linea::Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("u: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
