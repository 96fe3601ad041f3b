// The mesh fuzz_obj found that crashed OpenSubdiv's limit patches: through the C API it now
// evaluates.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

// Faces 0 and 2 fold round vertex 2, an interior vertex of valence 2, and
// share the boundary vertices 1 and 3; the semi-sharp crease (0, 1) ends at
// vertex 1. OpenSubdiv 3.5's Bfr patch of either fold face read crease data
// it had never written (ASan SEGV in Vtr::Level::findEdge); Linea evaluates
// such faces one level down (src/core/subdiv/fold_hazard.h).
const char* const kFoldObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 1 2 6 5\nf 2 3 4 8 7\nt crease 2/1/0 0 1 2.0\n";

linea_surface load_fold() {
  const auto path = std::filesystem::path(testing::TempDir()) / "linea_capi_fold.obj";
  std::ofstream(path) << kFoldObj;
  linea_surface s = nullptr;
  EXPECT_EQ(linea_surface_create_from_file(path.string().c_str(), nullptr, &s), LINEA_OK)
      << linea_last_error_message();
  std::filesystem::remove(path);
  return s;
}

// Catmull-Clark limit points are convex combinations of control points:
// inside the unit cube the control points span.
void expect_in_unit_cube(const double* p) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(std::isfinite(p[c]));
    EXPECT_GE(p[c], -1e-12);
    EXPECT_LE(p[c], 1.0 + 1e-12);
  }
}

TEST(FoldRegression, LimitPointsCurvatureAndFacesEvaluate) {
  linea_surface s = load_fold();
  ASSERT_NE(s, nullptr);
  std::vector<double> positions(3 * 8), normals(3 * 8), gaussian(8);
  ASSERT_EQ(linea_surface_limit_points(s, 0, positions.data(), normals.data(), 8), LINEA_OK)
      << linea_last_error_message();
  for (int v = 0; v < 8; ++v) {
    expect_in_unit_cube(&positions[3 * v]);
    const double length = std::hypot(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
    // At the valence-2 vertex the two limit tangents are parallel: no normal (zero) is a fair
    // answer there.
    if (v == 2 && length == 0.0) continue;
    EXPECT_NEAR(length, 1.0, 1e-12) << "vertex " << v;
  }
  EXPECT_EQ(linea_surface_limit_curvature(s, 0, gaussian.data(), nullptr, 8), LINEA_OK)
      << linea_last_error_message();
  for (double k : gaussian) EXPECT_TRUE(std::isfinite(k));
  // Inside every face, the two fold faces (0 and 2; the pentagon's first sub-face) included.
  for (int32_t face = 0; face < 3; ++face) {
    for (const auto& uv : {std::pair{0.25, 0.25}, std::pair{0.1, 0.4}, std::pair{0.4, 0.1}}) {
      double p[3], n[3];
      ASSERT_EQ(linea_surface_limit_evaluate(s, face, uv.first, uv.second, p, nullptr, nullptr, n),
                LINEA_OK)
          << "face " << face << ": " << linea_last_error_message();
      expect_in_unit_cube(p);
      EXPECT_NEAR(std::hypot(n[0], n[1], n[2]), 1.0, 1e-12);
    }
  }
  linea_surface_release(s);
}

TEST(FoldRegression, RefinedLevelsEvaluateToo) {
  linea_surface s = load_fold();
  ASSERT_NE(s, nullptr);
  ASSERT_EQ(linea_surface_refine(s, 2), LINEA_OK) << linea_last_error_message();
  size_t nv = 0, nf = 0, nfv = 0;
  ASSERT_EQ(linea_surface_level_counts(s, 2, &nv, &nf, &nfv), LINEA_OK);
  std::vector<double> positions(3 * nv);
  ASSERT_EQ(linea_surface_limit_points(s, 2, positions.data(), nullptr, nv), LINEA_OK)
      << linea_last_error_message();
  for (size_t v = 0; v < nv; ++v) expect_in_unit_cube(&positions[3 * v]);
  linea_surface_release(s);
}

}  // namespace
