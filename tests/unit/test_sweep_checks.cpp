// Unit tests of the sweep groundwork: diagnostics, parameter checks, sf by arc length, section
// frames.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh/control_mesh.h"
#include "core/sweep/checks.h"
#include "core/sweep/directrix_path.h"
#include "core/sweep/scaling.h"
#include "core/sweep/section_frame.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

const double pi = std::acos(-1.0);

// The test meshes: a 6 x 4 flat grid (vertex (i, j) is j * 7 + i), the same
// grid with face (2, 1) tagged as a hole, and an 8 x 6 torus (vertex (i, j) is j * 8 + i).
const mesh::ControlMesh& grid() {
  static const mesh::ControlMesh mesh(test::to_mesh_data(test::flat_grid(6, 4)));
  return mesh;
}
const mesh::ControlMesh& grid_with_hole() {
  static const mesh::ControlMesh mesh = [] {
    mesh::MeshData data = test::to_mesh_data(test::flat_grid(6, 4));
    data.holes = {8};  // the face with corners 9, 10, 17, 16
    return mesh::ControlMesh(data);
  }();
  return mesh;
}
const mesh::ControlMesh& torus() {
  static const mesh::ControlMesh mesh(test::to_mesh_data(test::torus(8, 6)));
  return mesh;
}

// Half a unit circle in the xz-plane from (-1, 0, 0) over (0, 0, 1) to (1, 0, 0).
std::vector<Vec3> semicircle(int segments = 4, double bulge = 1.0) {
  std::vector<Vec3> points;
  for (int i = 0; i <= segments; ++i) {
    const double theta = pi * (1.0 - static_cast<double>(i) / segments);
    points.push_back({std::cos(theta), 0.0, bulge * std::sin(theta)});
  }
  return points;
}

std::vector<Vec3> square_loop() {
  return {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
}

// A consistent constant rib along the middle row of the grid, vertices 15..19
// (interior, equal unit edges).
FeatureParams rib() {
  FeatureParams params;
  params.section.points = semicircle();
  params.directrix.vertices = {15, 16, 17, 18, 19};
  return params;
}

// A consistent rib around the torus's ring j = 0, closed.
FeatureParams ring_rib() {
  FeatureParams params;
  params.section.points = semicircle();
  params.directrix.vertices = {0, 1, 2, 3, 4, 5, 6, 7};
  params.directrix.closed = true;
  return params;
}

FeatureParams boss() {
  FeatureParams params;
  params.feature_class = FeatureClass::boss;
  params.section.points = square_loop();
  params.section.closed = true;
  params.directrix.curve = {{0, 0, 0}, {0, 0, 0.5}, {0, 0.2, 1}};
  return params;
}

Portion monotone(int32_t start, double k0, double k1) {
  return {start, PortionLaw::monotone, k0, k1};
}
Portion constant(int32_t start, double k) {
  return {start, PortionLaw::constant, k, k};
}

void set_mixed(FeatureParams& params, std::vector<Portion> portions) {
  params.scaling.behaviour = Behaviour::mixed;
  params.scaling.portions = std::move(portions);
}

std::string describe(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) text += "\n  " + to_string(d);
  return text.empty() ? " (none)" : text;
}

bool has(const std::vector<Diagnostic>& diagnostics, DiagnosticCode code,
         const std::string& parameter) {
  for (const Diagnostic& d : diagnostics)
    if (d.code == code && d.parameter == parameter) return true;
  return false;
}

// ---------------------------------------------------------------- codes

TEST(SweepDiagnostics, CodeNamesAreStableSnakeCaseAndUnique) {
  std::set<std::string> names;
  for (DiagnosticCode code : all_diagnostic_codes) {
    const std::string name = code_name(code);
    EXPECT_NE(name, "unknown");
    EXPECT_FALSE(name.empty());
    for (char c : name) EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '_') << name;
    EXPECT_TRUE(names.insert(name).second) << "duplicate name " << name;
  }
  EXPECT_STREQ(code_name(DiagnosticCode::negative_scale), "negative_scale");
  EXPECT_STREQ(code_name(DiagnosticCode::directrix_on_boundary), "directrix_on_boundary");
  EXPECT_EQ(static_cast<int>(DiagnosticCode::crease_sharpness_negative), 27);
  EXPECT_STREQ(code_name(static_cast<DiagnosticCode>(999)), "unknown");
  EXPECT_EQ(to_string({DiagnosticCode::alpha_not_positive, "alpha", "too small"}),
            "alpha_not_positive (alpha): too small");
}

// ---------------------------------------------------------------- consistent parameters

TEST(SweepChecks, ConsistentParametersPass) {
  struct GoodCase {
    std::string name;
    const mesh::ControlMesh* mesh;
    std::function<FeatureParams()> make;
  };
  const std::vector<GoodCase> cases = {
      {"constant rib", &grid(), [] { return rib(); }},
      {"groove along a path ending on the boundary", &grid(),
       [] {
         FeatureParams p = rib();
         p.feature_class = FeatureClass::groove;
         p.directrix.vertices = {14, 15, 16, 17, 18, 19, 20};
         return p;
       }},
      {"monotone rib", &grid(),
       [] {
         FeatureParams p = rib();
         p.scaling.behaviour = Behaviour::monotone;
         p.scaling.k0 = 1;
         p.scaling.k1 = 3;
         return p;
       }},
      {"mixed rib with a plateau", &grid(),
       [] {
         FeatureParams p = rib();
         set_mixed(p, {monotone(0, 0.5, 2), constant(1, 2), monotone(3, 2, 1)});
         return p;
       }},
      {"closed rib on the torus", &torus(), [] { return ring_rib(); }},
      {"closed rib given by repeating the first vertex", &torus(),
       [] {
         FeatureParams p = ring_rib();
         p.directrix.closed = false;
         p.directrix.vertices.push_back(0);
         return p;
       }},
      {"closed mixed rib", &torus(),
       [] {
         FeatureParams p = ring_rib();
         set_mixed(p, {monotone(0, 1, 2), monotone(4, 2, 1)});
         return p;
       }},
      {"bump", &grid(),
       [] {
         FeatureParams p = rib();
         p.feature_class = FeatureClass::bump;
         p.section.kind = SectionKind::cubic_bspline;
         set_mixed(p, {monotone(0, 0, 1), monotone(2, 1, 0)});
         return p;
       }},
      {"boss", &grid(), [] { return boss(); }},
      {"pocket whose loop repeats its first point", &grid(),
       [] {
         FeatureParams p = boss();
         p.feature_class = FeatureClass::pocket;
         p.section.closed = false;
         p.section.points.push_back(p.section.points.front());
         return p;
       }},
      {"unscaled sweep", &grid(),
       [] {
         FeatureParams p = rib();
         p.scaling.scale_width = p.scaling.scale_height = false;
         p.scaling.alpha = 0.25;
         p.insertion_level = 2;
         p.crease_sharpness = 1.5;
         return p;
       }},
  };
  for (const GoodCase& c : cases) {
    const auto diagnostics = check_feature(c.make(), *c.mesh);
    EXPECT_TRUE(diagnostics.empty()) << c.name << ":" << describe(diagnostics);
  }
}

// ---------------------------------------------------------------- one case per code

struct BadCase {
  std::string name;
  FeatureParams params;
  const mesh::ControlMesh* mesh;
  DiagnosticCode code;
  std::string parameter;
  std::string message_part;  // a phrase the stylist's sentence must contain
};

std::vector<BadCase> bad_cases() {
  std::vector<BadCase> cases;
  auto add = [&](std::string name, const mesh::ControlMesh& mesh, DiagnosticCode code,
                 std::string parameter, std::string message_part,
                 const std::function<void(FeatureParams&)>& edit, FeatureParams (*base)() = rib) {
    FeatureParams params = base();
    edit(params);
    cases.push_back({std::move(name), std::move(params), &mesh, code, std::move(parameter),
                     std::move(message_part)});
  };
  using C = DiagnosticCode;
  add("negative constant", grid(), C::negative_scale, "k", "k is -1",
      [](FeatureParams& p) { p.scaling.k = -1; });
  add("monotone without change", grid(), C::monotone_equal_factors, "k0, k1", "both 2",
      [](FeatureParams& p) {
        p.scaling.behaviour = Behaviour::monotone;
        p.scaling.k0 = p.scaling.k1 = 2;
      });
  add(
      "monotone on a closed directrix", torus(), C::monotone_closed_directrix, "directrix",
      "must be open",
      [](FeatureParams& p) {
        p.scaling.behaviour = Behaviour::monotone;
        p.scaling.k1 = 2;
      },
      ring_rib);
  add("mixed whose maximum is at the end", grid(), C::mixed_maximum_at_end, "portions",
      "maximum 3 is reached at the end", [](FeatureParams& p) {
        set_mixed(p, {monotone(0, 1, 2), monotone(2, 2, 3)});
      });
  add(
      "closed mixed ending elsewhere", torus(), C::mixed_closed_mismatch, "portions",
      "starts at 1 and the last portion ends at 1.5",
      [](FeatureParams& p) {
        set_mixed(p, {monotone(0, 1, 2), monotone(4, 2, 1.5)});
      },
      ring_rib);
  add("mixed with a jump", grid(), C::mixed_discontinuous, "portions[1].k0",
      "portion 1 starts at scale 1.5, but portion 0 ends there (position 2) at 2",
      [](FeatureParams& p) {
        set_mixed(p, {monotone(0, 1, 2), monotone(2, 1.5, 1)});
      });
  add("mixed without portions", grid(), C::portions_missing, "portions", "at least one portion",
      [](FeatureParams& p) { set_mixed(p, {}); });
  add("portions out of order", grid(), C::portions_unordered, "portions[2].start",
      "not after the previous portion's start (position 3)", [](FeatureParams& p) {
        set_mixed(p, {monotone(0, 1, 2), monotone(3, 2, 1.5), monotone(2, 1.5, 1)});
      });
  add("first portion not at the start", grid(), C::portions_do_not_cover, "portions[0].start",
      "first portion starts at position 1", [](FeatureParams& p) {
        set_mixed(p, {monotone(1, 1, 2), monotone(3, 2, 1)});
      });
  add("portion off the directrix", grid(), C::portion_start_not_on_directrix, "portions[1].start",
      "positions 0 to 4", [](FeatureParams& p) {
        set_mixed(p, {monotone(0, 1, 2), monotone(9, 2, 1)});
      });
  add("portion at the very end", grid(), C::portion_empty, "portions[2].start", "covers nothing",
      [](FeatureParams& p) {
        set_mixed(p, {monotone(0, 1, 2), monotone(2, 2, 1), constant(4, 1)});
      });
  add("flat everywhere", grid(), C::scale_zero_everywhere, "k", "would be flat",
      [](FeatureParams& p) { p.scaling.k = 0; });
  add("scaling switched off", grid(), C::scale_has_no_effect, "scale_width, scale_height",
      "monotone scale has no effect", [](FeatureParams& p) {
        p.scaling.behaviour = Behaviour::monotone;
        p.scaling.k1 = 2;
        p.scaling.scale_width = p.scaling.scale_height = false;
      });
  add("zero pre-scale", grid(), C::alpha_not_positive, "alpha", "alpha is 0",
      [](FeatureParams& p) { p.scaling.alpha = 0; });
  add(
      "closed bump", torus(), C::vanishing_needs_open_directrix, "directrix",
      "a bump vanishes at both of its ends",
      [](FeatureParams& p) { p.feature_class = FeatureClass::bump; }, ring_rib);
  add(
      "boss along a closed curve", grid(), C::swept_region_needs_open_directrix, "directrix",
      "a boss is swept along an open curve", [](FeatureParams& p) { p.directrix.closed = true; },
      boss);
  add("section of one point", grid(), C::section_too_few_points, "section", "it has 1",
      [](FeatureParams& p) {
        p.section.points = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
      });
  add("twisted section", grid(), C::section_not_planar, "section", "not planar",
      [](FeatureParams& p) {
        p.section.points = {{0, 0, 0}, {1, 0, 1}, {2, 1, 1}, {3, 0, 0}};
      });
  add("section that closes on itself", grid(), C::section_endpoints_coincide, "section",
      "first and last points coincide",
      [](FeatureParams& p) { p.section.points.push_back(p.section.points.front()); });
  add(
      "open section for a boss", grid(), C::section_not_closed, "section", "closed loop",
      [](FeatureParams& p) { p.section.closed = false; }, boss);
  add("directrix of one vertex", grid(), C::directrix_too_short, "directrix", "it has 1",
      [](FeatureParams& p) { p.directrix.vertices = {17}; });
  add("directrix with a jump", grid(), C::directrix_not_connected, "directrix[2]",
      "jumps from vertex 16 to vertex 18, which are not joined by an edge", [](FeatureParams& p) {
        p.directrix.vertices = {15, 16, 18, 19};
      });
  add("directrix turning back", grid(), C::directrix_repeats_vertex, "directrix[3]",
      "passes through vertex 16 twice (at positions 1 and 3)", [](FeatureParams& p) {
        p.directrix.vertices = {15, 16, 17, 16};
      });
  add("directrix along the boundary", grid(), C::directrix_on_boundary, "directrix[0]",
      "runs along the boundary of the surface from vertex 1 to vertex 2", [](FeatureParams& p) {
        p.directrix.vertices = {1, 2};
      });
  add("directrix leaving the mesh", grid(), C::directrix_vertex_out_of_range, "directrix[2]",
      "vertex 99, but the mesh has vertices 0 to 34", [](FeatureParams& p) {
        p.directrix.vertices = {15, 16, 99};
      });
  add("k is not a number", grid(), C::non_finite_value, "k", "not a finite number",
      [](FeatureParams& p) { p.scaling.k = std::nan(""); });
  add("negative insertion level", grid(), C::insertion_level_invalid, "insertion_level",
      "-1 for the default", [](FeatureParams& p) { p.insertion_level = -2; });
  add("negative crease", grid(), C::crease_sharpness_negative, "crease_sharpness",
      "sharpness is -1", [](FeatureParams& p) { p.crease_sharpness = -1; });
  return cases;
}

TEST(SweepChecks, EachBadCaseReportsExactlyItsCode) {
  for (const BadCase& c : bad_cases()) {
    const auto diagnostics = check_feature(c.params, *c.mesh);
    ASSERT_EQ(diagnostics.size(), 1u) << c.name << ":" << describe(diagnostics);
    const Diagnostic& d = diagnostics.front();
    EXPECT_EQ(d.code, c.code) << c.name << ":" << describe(diagnostics);
    EXPECT_EQ(d.parameter, c.parameter) << c.name << ":" << describe(diagnostics);
    EXPECT_NE(d.message.find(c.message_part), std::string::npos)
        << c.name << ": expected \"" << c.message_part << "\" in \"" << d.message << "\"";
  }
}

TEST(SweepChecks, EveryCodeIsExercised) {
  std::set<DiagnosticCode> produced;
  for (const BadCase& c : bad_cases())
    for (const Diagnostic& d : check_feature(c.params, *c.mesh)) produced.insert(d.code);
  // The construction's own codes are produced by the insertion tests.
  std::size_t check_codes = 0;
  for (DiagnosticCode code : all_diagnostic_codes) {
    if (is_construction_code(code)) continue;
    ++check_codes;
    EXPECT_EQ(produced.count(code), 1u) << "no test produces " << code_name(code);
  }
  EXPECT_EQ(produced.size(), check_codes);
}

// ---------------------------------------------------------------- all failures at once

TEST(SweepChecks, ReportsEveryFailureTogether) {
  FeatureParams params = rib();
  params.section.points[2] = {0, 0, INFINITY};
  params.directrix.vertices = {15, 16, 18, 18, 1000};
  params.scaling.behaviour = Behaviour::monotone;
  params.scaling.k0 = -1;
  params.scaling.k1 = -2;
  params.scaling.alpha = -0.5;
  params.insertion_level = -3;
  params.crease_sharpness = std::nan("");
  const auto diagnostics = check_feature(params, grid());
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::non_finite_value, "section[2]"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::directrix_not_connected, "directrix[2]"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::directrix_repeats_vertex, "directrix[3]"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::directrix_vertex_out_of_range, "directrix[4]"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::negative_scale, "k0"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::negative_scale, "k1"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::alpha_not_positive, "alpha"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::insertion_level_invalid, "insertion_level"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::non_finite_value, "crease_sharpness"));
  EXPECT_EQ(diagnostics.size(), 9u) << describe(diagnostics);
}

TEST(SweepChecks, SeveralMixedFailuresTogether) {
  FeatureParams params = rib();
  set_mixed(params, {monotone(0, 1, 2), monotone(2, 1.5, 3), monotone(3, 2.5, 4)});
  const auto diagnostics = check_feature(params, grid());
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::mixed_discontinuous, "portions[1].k0"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::mixed_discontinuous, "portions[2].k0"));
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::mixed_maximum_at_end, "portions"));
  EXPECT_EQ(diagnostics.size(), 3u) << describe(diagnostics);
}

// ---------------------------------------------------------------- directrix details

TEST(SweepChecks, DirectrixBoundaryAndHoles) {
  FeatureParams params = rib();
  // A whole row along the bottom boundary: every edge is reported, no vertex twice.
  params.directrix.vertices = {1, 2, 3, 4};
  auto diagnostics = check_feature(params, grid());
  EXPECT_EQ(diagnostics.size(), 3u) << describe(diagnostics);
  for (const Diagnostic& d : diagnostics) EXPECT_EQ(d.code, DiagnosticCode::directrix_on_boundary);

  // Through a vertex on a hole's border, on interior edges: the vertex is named.
  params.directrix.vertices = {8, 9, 2};
  diagnostics = check_feature(params, grid_with_hole());
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics);
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::directrix_on_boundary, "directrix[1]"));
  EXPECT_NE(diagnostics[0].message.find("vertex 9, which lies on the border of a hole"),
            std::string::npos)
      << diagnostics[0].message;
  // The same path on the grid without the hole is fine (its end 2 may touch the boundary).
  EXPECT_TRUE(check_feature(params, grid()).empty());

  // Along the hole's edge 9 - 10.
  params.directrix.vertices = {8, 9, 10, 11};
  diagnostics = check_feature(params, grid_with_hole());
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics);
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::directrix_on_boundary, "directrix[1]"));
  EXPECT_NE(diagnostics[0].message.find("runs along the border of a hole"), std::string::npos);
}

TEST(SweepChecks, ClosedDirectrixNeedsItsClosingEdge) {
  FeatureParams params = rib();
  params.directrix.vertices = {15, 16, 17};
  params.directrix.closed = true;
  const auto diagnostics = check_feature(params, grid());
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics);
  EXPECT_EQ(diagnostics[0].code, DiagnosticCode::directrix_not_connected);
  EXPECT_EQ(diagnostics[0].parameter, "directrix");
  EXPECT_NE(diagnostics[0].message.find("last vertex 17 and its first vertex 15"),
            std::string::npos);
}

TEST(SweepChecks, ClosedDirectrixSpellingsAgree) {
  DirectrixParams flagged{{0, 1, 2, 3}, true, {}};
  DirectrixParams repeated{{0, 1, 2, 3, 0}, false, {}};
  DirectrixParams both{{0, 1, 2, 3, 0}, true, {}};
  for (const DirectrixParams& d : {flagged, repeated, both}) {
    const DirectrixPath path = normalise_directrix(d);
    EXPECT_TRUE(path.closed);
    EXPECT_EQ(path.vertices, (std::vector<int32_t>{0, 1, 2, 3}));
  }
  // A monotone scale is refused on a closed directrix whichever spelling is used.
  FeatureParams params = ring_rib();
  params.directrix.closed = false;
  params.directrix.vertices.push_back(0);
  params.scaling.behaviour = Behaviour::monotone;
  params.scaling.k1 = 2;
  EXPECT_TRUE(
      has(check_feature(params, torus()), DiagnosticCode::monotone_closed_directrix, "directrix"));
  // A closed path of two vertices is too short (its closing edge would be its only edge).
  params = ring_rib();
  params.directrix.vertices = {0, 1, 0};
  EXPECT_TRUE(
      has(check_feature(params, torus()), DiagnosticCode::directrix_too_short, "directrix"));
}

TEST(SweepChecks, BumpNeedsAnInteriorVertex) {
  FeatureParams params = rib();
  params.feature_class = FeatureClass::cavity;
  params.directrix.vertices = {16, 17};
  const auto diagnostics = check_feature(params, grid());
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics);
  EXPECT_EQ(diagnostics[0].code, DiagnosticCode::directrix_too_short);
  EXPECT_NE(diagnostics[0].message.find("a cavity vanishes at both ends"), std::string::npos);
}

TEST(SweepChecks, BossChecksItsCurveNotAVertexPath) {
  FeatureParams params = boss();
  params.directrix.vertices = {1000, 2000};  // ignored by a boss
  EXPECT_TRUE(check_feature(params, grid()).empty());
  params.directrix.curve = {{0, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, NAN, 2}};
  const auto diagnostics = check_feature(params, grid());
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics);
  EXPECT_TRUE(has(diagnostics, DiagnosticCode::non_finite_value, "directrix.curve[3]"));
  params.directrix.curve.pop_back();
  EXPECT_TRUE(has(check_feature(params, grid()), DiagnosticCode::directrix_repeats_vertex,
                  "directrix.curve[2]"));
  params.directrix.curve = {{1, 1, 1}};
  EXPECT_TRUE(
      has(check_feature(params, grid()), DiagnosticCode::directrix_too_short, "directrix.curve"));
  // The section must enclose a region.
  params = boss();
  params.section.points = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_TRUE(
      has(check_feature(params, grid()), DiagnosticCode::section_too_few_points, "section"));
}

TEST(SweepChecks, SectionMarkedClosedIsRefusedForARib) {
  FeatureParams params = rib();
  params.section.closed = true;
  const auto diagnostics = check_feature(params, grid());
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics);
  EXPECT_EQ(diagnostics[0].code, DiagnosticCode::section_endpoints_coincide);
  EXPECT_NE(diagnostics[0].message.find("marked closed"), std::string::npos);
}

TEST(SweepChecks, PlanarityToleranceIsRelativeToTheSectionSize) {
  // The same slightly warped section, at two scales: the verdict does not change.
  for (double size : {1e-3, 1.0, 1e4}) {
    FeatureParams params = rib();
    params.section.points = {{0, 0, 0}, {size, 0, size}, {2 * size, 0, size}, {3 * size, 0, 0}};
    EXPECT_TRUE(check_feature(params, grid()).empty()) << size;
    params.section.points[1][1] = 1e-3 * size;  // out of the xz-plane by 1e-3 of the size
    EXPECT_TRUE(has(check_feature(params, grid()), DiagnosticCode::section_not_planar, "section"))
        << size;
    params.section.points[1][1] = 1e-6 * size;  // within the default 1e-4
    EXPECT_TRUE(check_feature(params, grid()).empty()) << size;
  }
}

TEST(SweepChecks, MixedMayPeakOnAPlateauButNotAtAnEnd) {
  FeatureParams params = rib();
  set_mixed(params, {constant(0, 2), monotone(2, 2, 1)});
  auto diagnostics = check_feature(params, grid());
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics);
  EXPECT_NE(diagnostics[0].message.find("at the start"), std::string::npos);
  set_mixed(params, {constant(0, 2)});
  diagnostics = check_feature(params, grid());
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics);
  EXPECT_NE(diagnostics[0].message.find("at both ends"), std::string::npos);
}

// ---------------------------------------------------------------- sf by arc length

std::vector<double> sf_values(const FeatureParams& params, const mesh::ControlMesh& mesh) {
  return scale_at_vertices(params, directrix_polyline(params, mesh));
}

void expect_values(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
    EXPECT_NEAR(actual[i], expected[i], 1e-12) << "vertex " << i;
}

TEST(SweepScaling, ConstantAndMonotoneOnEqualEdges) {
  FeatureParams params = rib();
  params.scaling.k = 2;
  expect_values(sf_values(params, grid()), {2, 2, 2, 2, 2});
  params.scaling.behaviour = Behaviour::monotone;
  params.scaling.k0 = 1;
  params.scaling.k1 = 3;
  expect_values(sf_values(params, grid()), {1, 1.5, 2, 2.5, 3});
  expect_values(arc_length_parameters(directrix_polyline(params, grid())), {0, 0.25, 0.5, 0.75, 1});
}

TEST(SweepScaling, MonotoneFollowsArcLengthNotVertexCount) {
  FeatureParams params = rib();
  params.scaling.behaviour = Behaviour::monotone;
  params.scaling.k0 = 0;
  params.scaling.k1 = 4;
  const curves::Polyline uneven{{{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {4, 0, 0}}, false};
  expect_values(scale_at_vertices(params, uneven), {0, 1, 3, 4});
  // On a non-flat directrix the edges' true lengths count.
  const mesh::ControlMesh bumpy(
      test::to_mesh_data(test::grid(4, 2, [](int i, int) { return i == 2 ? 1.0 : 0.0; })));
  params.directrix.vertices = {6, 7, 8};  // (1,1) (2,1) (3,1): both edges sqrt(2)
  expect_values(sf_values(params, bumpy), {0, 2, 4});
}

TEST(SweepScaling, MixedPortions) {
  FeatureParams params = rib();
  set_mixed(params, {monotone(0, 0.5, 2), monotone(2, 2, 0.5)});
  expect_values(sf_values(params, grid()), {0.5, 1.25, 2, 1.25, 0.5});
  set_mixed(params, {monotone(0, 1, 2), constant(1, 2), monotone(3, 2, 1)});
  expect_values(sf_values(params, grid()), {1, 2, 2, 2, 1});
  // Between vertices sf is linear in arc length within each portion.
  const ScaleFunction sf(params.scaling, {0, 1, 2, 3, 4}, false);
  EXPECT_NEAR(sf.total_length(), 4.0, 1e-12);
  EXPECT_NEAR(sf.at(0.125), 1.5, 1e-12);
  EXPECT_NEAR(sf.at(0.5), 2.0, 1e-12);
  EXPECT_NEAR(sf.at(0.875), 1.5, 1e-12);
  EXPECT_NEAR(sf.at_length(-1), 1.0, 1e-12);  // clamped
}

TEST(SweepScaling, ClosedDirectrixIncludesTheClosingEdge) {
  FeatureParams params = ring_rib();
  set_mixed(params, {monotone(0, 1, 2), monotone(4, 2, 1)});
  // Eight equal chords; the second portion runs 4 -> 7 and back to 0.
  expect_values(sf_values(params, torus()), {1, 1.25, 1.5, 1.75, 2, 1.75, 1.5, 1.25});
  expect_values(arc_length_parameters(directrix_polyline(params, torus())),
                {0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875});
}

TEST(SweepScaling, BumpEndsVanish) {
  FeatureParams params = rib();
  params.feature_class = FeatureClass::bump;
  params.scaling.k = 1.5;
  expect_values(sf_values(params, grid()), {0, 1.5, 1.5, 1.5, 0});
  set_mixed(params, {monotone(0, 0, 1), monotone(2, 1, 0)});
  expect_values(sf_values(params, grid()), {0, 0.5, 1, 0.5, 0});
  // Width unscaled, alpha 2: the interior keeps width 2, height follows sf;
  // the vanishing ends are a point all the same.
  params.scaling.alpha = 2;
  params.scaling.scale_width = false;
  const auto scales = section_scales_at_vertices(params, directrix_polyline(params, grid()));
  ASSERT_EQ(scales.size(), 5u);
  EXPECT_DOUBLE_EQ(scales[0].width, 0.0);
  EXPECT_DOUBLE_EQ(scales[0].height, 0.0);
  EXPECT_DOUBLE_EQ(scales[1].width, 2.0);
  EXPECT_DOUBLE_EQ(scales[1].height, 1.0);
  EXPECT_DOUBLE_EQ(scales[2].width, 2.0);
  EXPECT_DOUBLE_EQ(scales[2].height, 2.0);
  EXPECT_DOUBLE_EQ(scales[4].height, 0.0);
}

TEST(SweepScaling, SectionScaleCombinesAlphaAndSf) {
  ScalingParams scaling;
  scaling.alpha = 0.5;
  SectionScale s = section_scale(scaling, 3.0);
  EXPECT_DOUBLE_EQ(s.width, 1.5);
  EXPECT_DOUBLE_EQ(s.height, 1.5);
  scaling.scale_height = false;
  s = section_scale(scaling, 3.0);
  EXPECT_DOUBLE_EQ(s.width, 1.5);
  EXPECT_DOUBLE_EQ(s.height, 0.5);
}

TEST(SweepScaling, RefusesPortionsTheChecksWouldRefuse) {
  ScalingParams scaling;
  scaling.behaviour = Behaviour::mixed;
  EXPECT_THROW(ScaleFunction(scaling, {0, 1, 2}, false), Error);
  scaling.portions = {monotone(1, 1, 2)};
  EXPECT_THROW(ScaleFunction(scaling, {0, 1, 2}, false), Error);
  scaling.portions = {monotone(0, 1, 2), monotone(5, 2, 1)};
  EXPECT_THROW(ScaleFunction(scaling, {0, 1, 2}, false), Error);
  scaling.portions = {monotone(0, 1, 2), monotone(2, 2, 1), monotone(1, 1, 1)};
  EXPECT_THROW(ScaleFunction(scaling, {0, 1, 2, 3}, false), Error);
  EXPECT_THROW(ScaleFunction(ScalingParams{}, {}, false), Error);
  // The directrix polyline names a vertex the mesh does not have.
  FeatureParams params = rib();
  params.directrix.vertices = {15, 99};
  EXPECT_THROW(directrix_polyline(params, grid()), Error);
}

// ---------------------------------------------------------------- section frame

void expect_vec(const Vec3& actual, const Vec3& expected, double tolerance = 1e-12) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "component " << c;
}

void expect_orthonormal_right_handed(const SectionFrame& f) {
  for (const Vec3* v : {&f.x_axis, &f.y_axis, &f.z_axis}) {
    for (double c : *v) EXPECT_TRUE(std::isfinite(c));
    EXPECT_NEAR(curves::norm(*v), 1.0, 1e-12);
  }
  for (double c : f.origin) EXPECT_TRUE(std::isfinite(c));
  EXPECT_NEAR(curves::dot(f.x_axis, f.y_axis), 0.0, 1e-12);
  expect_vec(curves::cross(f.x_axis, f.y_axis), f.z_axis);
}

TEST(SectionFrame, SemicircleBulgingUp) {
  const SectionFrame frame = section_frame(semicircle());
  EXPECT_EQ(frame.kind, FrameKind::regular);
  expect_vec(frame.origin, {0, 0, 0});
  expect_vec(frame.x_axis, {1, 0, 0});
  expect_vec(frame.y_axis, {0, 0, 1});
  expect_vec(frame.z_axis, {0, -1, 0});
  expect_orthonormal_right_handed(frame);

  const SectionProfile profile = section_profile(semicircle());
  EXPECT_NEAR(profile.width, 2.0, 1e-12);
  EXPECT_NEAR(profile.height, 1.0, 1e-12);
  ASSERT_EQ(profile.points.size(), 5u);
  EXPECT_NEAR(profile.points[0][0], -1.0, 1e-12);
  EXPECT_NEAR(profile.points[0][1], 0.0, 1e-12);
  EXPECT_NEAR(profile.points[1][0], -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(profile.points[1][1], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(profile.points[4][0], 1.0, 1e-12);
}

TEST(SectionFrame, BulgeAndOrderDecideTheAxes) {
  // Bulging down: Y' follows the bulge.
  SectionFrame frame = section_frame(semicircle(4, -1.0));
  expect_vec(frame.x_axis, {1, 0, 0});
  expect_vec(frame.y_axis, {0, 0, -1});
  expect_orthonormal_right_handed(frame);
  // Reversed: X' runs from the new S0 to the new Sm-1, Y' still up.
  std::vector<Vec3> reversed = semicircle();
  std::reverse(reversed.begin(), reversed.end());
  frame = section_frame(reversed);
  expect_vec(frame.x_axis, {-1, 0, 0});
  expect_vec(frame.y_axis, {0, 0, 1});
  expect_orthonormal_right_handed(frame);
  // No net bulge (an antisymmetric S): the first farthest point is on +Y'.
  frame = section_frame({{-1, 0, 0}, {-0.5, 0, 0.4}, {0.5, 0, -0.4}, {1, 0, 0}});
  expect_vec(frame.y_axis, {0, 0, 1});
}

TEST(SectionFrame, ProfileDoesNotDependOnPlacement) {
  // Rotate the semicircle about an oblique axis and move it far away.
  const Vec3 axis = curves::normalized({1, 2, 3});
  const double angle = 0.7, c = std::cos(angle), s = std::sin(angle);
  auto place = [&](const Vec3& p) {
    // Rodrigues' rotation, then a translation.
    const Vec3 rotated =
        curves::add(curves::add(curves::scale(p, c), curves::scale(curves::cross(axis, p), s)),
                    curves::scale(axis, curves::dot(axis, p) * (1 - c)));
    return curves::add(rotated, {100, -50, 7});
  };
  std::vector<Vec3> moved;
  for (const Vec3& p : semicircle(6)) moved.push_back(place(p));
  const SectionProfile original = section_profile(semicircle(6));
  const SectionProfile placed = section_profile(moved);
  EXPECT_EQ(placed.frame.kind, FrameKind::regular);
  expect_orthonormal_right_handed(placed.frame);
  expect_vec(placed.frame.origin, place({0, 0, 0}), 1e-11);
  expect_vec(placed.frame.y_axis, curves::sub(place({0, 0, 1}), place({0, 0, 0})), 1e-12);
  for (std::size_t i = 0; i < moved.size(); ++i) {
    EXPECT_NEAR(placed.points[i][0], original.points[i][0], 1e-11);
    EXPECT_NEAR(placed.points[i][1], original.points[i][1], 1e-11);
    expect_vec(from_frame(placed.frame, placed.points[i]), moved[i], 1e-11);
  }
}

TEST(SectionFrame, CollinearSectionChoosesAPlane) {
  SectionFrame frame = section_frame({{-1, 0, 0}, {0, 0, 0}, {2, 0, 0}});
  EXPECT_EQ(frame.kind, FrameKind::collinear);
  expect_vec(frame.origin, {0.5, 0, 0});
  expect_vec(frame.x_axis, {1, 0, 0});
  expect_vec(frame.y_axis, {0, 0, 1});  // the plane containing x and z
  expect_orthonormal_right_handed(frame);
  frame = section_frame({{0, 0, 0}, {0, 0, 3}});
  expect_vec(frame.x_axis, {0, 0, 1});
  expect_vec(frame.y_axis, {0, 1, 0});
  expect_orthonormal_right_handed(frame);
  frame = section_frame({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}});
  expect_vec(frame.y_axis, {0, 0, 1});
  expect_orthonormal_right_handed(frame);
}

TEST(SectionFrame, DegenerateSectionsGiveFiniteFrames) {
  SectionFrame frame = section_frame({});
  EXPECT_EQ(frame.kind, FrameKind::point);
  expect_orthonormal_right_handed(frame);
  frame = section_frame({{1, 2, 3}, {1, 2, 3}});
  EXPECT_EQ(frame.kind, FrameKind::point);
  expect_vec(frame.origin, {1, 2, 3});
  expect_orthonormal_right_handed(frame);
  // A closed loop: centroid, principal axis, and the loop's normal.
  std::vector<Vec3> loop = {{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {0, 1, 0}, {0, 0, 0}};
  frame = section_frame(loop);
  EXPECT_EQ(frame.kind, FrameKind::closed_loop);
  expect_vec(frame.origin, {2, 0.5, 0});  // the closing repeat counts once
  expect_vec(frame.x_axis, {1, 0, 0});
  expect_vec(frame.z_axis, {0, 0, 1});
  expect_orthonormal_right_handed(frame);
  // The same loop marked closed instead of repeating its first point.
  loop.pop_back();
  const SectionFrame flagged = section_frame(loop, true);
  EXPECT_EQ(flagged.kind, FrameKind::closed_loop);
  expect_vec(flagged.origin, frame.origin);
  expect_vec(flagged.x_axis, frame.x_axis);
  expect_vec(flagged.z_axis, frame.z_axis);
  EXPECT_DOUBLE_EQ(section_profile(loop, true).width, 0.0);
  EXPECT_NEAR(section_profile(loop, true).height, 0.5, 1e-12);
  // A loop that goes out and back along a line.
  frame = section_frame({{0, 0, 0}, {1, 1, 1}, {0, 0, 0}});
  EXPECT_EQ(frame.kind, FrameKind::closed_loop);
  expect_orthonormal_right_handed(frame);
  const SectionProfile profile = section_profile({{0, 0, 0}, {0, 0, 0}});
  EXPECT_DOUBLE_EQ(profile.width, 0.0);
  EXPECT_DOUBLE_EQ(profile.height, 0.0);
}

}  // namespace
}  // namespace linea::sweep
