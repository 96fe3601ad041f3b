// Unit tests of the section copies along the directrix: frames, scaling, mitre at corners.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sweep/section_copies.h"

namespace linea::sweep {
namespace {

// A tent-shaped section of width 2 and height 1, drawn in the xz-plane.
SectionProfile tent() { return section_profile({{-1, 0, 0}, {-0.5, 0, 0.8}, {0.5, 0, 0.8}, {1, 0, 0}}); }

curves::Polyline path(std::vector<Vec3> points, bool closed = false) {
  curves::Polyline p;
  p.points = std::move(points);
  p.closed = closed;
  return p;
}

std::vector<SectionScale> unit_scales(std::size_t n) { return std::vector<SectionScale>(n); }

// Distance from point q to the infinite line through a and b (in 3D).
double line_distance(const Vec3& q, const Vec3& a, const Vec3& b) {
  const Vec3 d = curves::sub(b, a), w = curves::sub(q, a);
  const Vec3 c = subdiv::cross(d, w);
  return curves::norm(c) / curves::norm(d);
}

TEST(SectionCopies, StraightDirectrixTranslatesTheProfile) {
  const auto d = path({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  const std::vector<Vec3> up(3, Vec3{0, 0, 1});
  const auto frames = directrix_frames(d, up, false);
  const auto copies = place_section_copies(tent(), frames, unit_scales(3));
  ASSERT_EQ(copies.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(frames[i].mitre, 1.0, 1e-15);
    // S0 on the left of the direction of travel (+y), Sm-1 on the right.
    EXPECT_NEAR(copies[i][0][0], i, 1e-15);
    EXPECT_NEAR(copies[i][0][1], 1.0, 1e-15);
    EXPECT_NEAR(copies[i][3][1], -1.0, 1e-15);
    EXPECT_NEAR(copies[i][1][2], 0.8, 1e-15);  // the profile's height along the normal
    EXPECT_NEAR(copies[i][1][1], 0.5, 1e-15);
  }
}

TEST(SectionCopies, IntrusionGoesAgainstTheNormal) {
  const auto d = path({{0, 0, 0}, {1, 0, 0}});
  const std::vector<Vec3> up(2, Vec3{0, 0, 1});
  const auto copies = place_section_copies(tent(), directrix_frames(d, up, true), unit_scales(2));
  EXPECT_NEAR(copies[0][1][2], -0.8, 1e-15);
}

TEST(SectionCopies, ScalesWidthAndHeightSeparately) {
  const auto d = path({{0, 0, 0}, {1, 0, 0}});
  const std::vector<Vec3> up(2, Vec3{0, 0, 1});
  std::vector<SectionScale> scales = {{2.0, 0.5}, {1.0, 3.0}};
  const auto copies = place_section_copies(tent(), directrix_frames(d, up, false), scales);
  EXPECT_NEAR(copies[0][0][1], 2.0, 1e-15);
  EXPECT_NEAR(copies[0][1][2], 0.4, 1e-15);
  EXPECT_NEAR(copies[1][0][1], 1.0, 1e-15);
  EXPECT_NEAR(copies[1][2][2], 2.4, 1e-15);
}

// At a 90-degree corner between two unstretched ends the stretch s solves
// (cos 45 + 4 s + cos 45) / 6 = 1: the limit, which averages the copies with
// weights (1, 4, 1) / 6, keeps the half width (the plain mitre, sqrt 2,
// would leave it 18 % wider). The corner copy's ends lie s cos 45 half
// widths from both legs.
TEST(SectionCopies, CornerStretchKeepsTheLimitWidth) {
  const auto d = path({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  const std::vector<Vec3> up(3, Vec3{0, 0, 1});
  const auto frames = directrix_frames(d, up, false);
  EXPECT_NEAR(frames[1].turn, std::acos(-1.0) / 2, 1e-15);
  const double s = (6.0 - std::sqrt(2.0)) / 4.0;
  EXPECT_NEAR(frames[1].mitre, s, 1e-14);
  EXPECT_EQ(frames[0].mitre, 1.0);
  EXPECT_EQ(frames[2].mitre, 1.0);
  const auto copies = place_section_copies(tent(), frames, unit_scales(3));
  for (std::size_t end : {std::size_t{0}, std::size_t{3}}) {
    const Vec3& corner = copies[1][end];
    EXPECT_NEAR(line_distance(corner, d.points[0], d.points[1]), s * std::sqrt(0.5), 1e-14);
    EXPECT_NEAR(line_distance(corner, d.points[1], d.points[2]), s * std::sqrt(0.5), 1e-14);
  }
}

TEST(SectionCopies, FramesAreOrthonormalOnACurvedSurface) {
  // A closed circle on a sphere-like surface with tilted normals.
  std::vector<Vec3> points, normals;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::acos(-1.0) * i / n;
    points.push_back({std::cos(a), std::sin(a), 0.5});
    normals.push_back(subdiv::normalized({std::cos(a), std::sin(a), 0.5}));
  }
  const auto frames = directrix_frames(path(points, true), normals, false);
  for (const auto& f : frames) {
    EXPECT_NEAR(subdiv::dot(f.across, f.across), 1.0, 1e-14);
    EXPECT_NEAR(subdiv::dot(f.across, f.normal), 0.0, 1e-14);
    EXPECT_NEAR(subdiv::dot(f.along, f.normal), 0.0, 1e-14);
    EXPECT_NEAR(subdiv::dot(f.along, f.across), 0.0, 1e-14);
    // Seen in the tilted tangent planes the circle turns less than in its own plane.
    EXPECT_GT(f.mitre, 1.0);
    EXPECT_LT(f.mitre, 6.0 / (4.0 + 2.0 * std::cos(2 * std::acos(-1.0) / n)));
  }
  // With normals along the circle's axis, the 12-gon turns 30 degrees at each
  // vertex and every copy is stretched alike: s (cos 30 + 4 + cos 30) = 6.
  const std::vector<Vec3> up(n, Vec3{0, 0, 1});
  for (const auto& f : directrix_frames(path(points, true), up, false))
    EXPECT_NEAR(f.mitre, 6.0 / (4.0 + 2.0 * std::cos(2 * std::acos(-1.0) / n)), 1e-12);
}

TEST(SectionCopies, SharpReversalIsCapped) {
  const auto d = path({{0, 0, 0}, {1, 0, 0}, {0, 0.01, 0}});
  const std::vector<Vec3> up(3, Vec3{0, 0, 1});
  const auto frames = directrix_frames(d, up, false);
  EXPECT_GT(frames[1].mitre, 1.0);
  EXPECT_LE(frames[1].mitre, max_mitre);
  for (const auto& f : frames) EXPECT_TRUE(std::isfinite(f.across[0]));
}

}  // namespace
}  // namespace linea::sweep
