// Unit tests of a character line as one history entry of a surface: undo/redo, regeneration, failure, model file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "core/error.h"
#include "core/model/feature_model.h"
#include "core/model/model_file.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"
#include "support/surface_snapshot.h"

namespace linea::model {
namespace {

constexpr int n = 12;  // a flat 12 x 12 grid of unit squares

subdiv::Surface flat_surface() { return subdiv::Surface(test::to_mesh_data(test::flat_grid(n, n)), {}); }

int32_t grid_vertex(int i, int j) { return j * (n + 1) + i; }

std::vector<bspline_model::Vec3> circle(double cx, double cy, double r, double z, int count) {
  std::vector<bspline_model::Vec3> line;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * M_PI * k / count;
    line.push_back({cx + r * std::cos(a), cy + r * std::sin(a), z});
  }
  line.push_back(line.front());  // closed: the first point repeated
  return line;
}

// A slanted line lifted over the middle of the grid, inside a circle of radius 4.
bspline_model::CharlineParams ridge(double lift = 0.3) {
  bspline_model::CharlineParams p;
  p.targets.push_back({{{4.0, 5.0, lift}, {8.0, 7.0, 2.0 * lift}}, {}});
  p.limiting.push_back(circle(6, 6, 4, 0.0, 48));
  p.max_steps = 0;  // one solve: these tests are about the history, not the accuracy
  return p;
}

// A small line on top of a lifted patch: it fits only while the patch stands.
bspline_model::CharlineParams crest(double height) {
  bspline_model::CharlineParams p;
  p.targets.push_back({{{5.6, 5.8, height + 0.1}, {6.4, 6.3, height + 0.1}}, {}});
  p.limiting.push_back(circle(6, 6, 2.0, height, 24));
  p.target_points = 4;
  p.limiting_points = 12;
  p.max_steps = 0;
  return p;
}

sweep::FeatureParams rib(double k) {
  sweep::FeatureParams p;
  p.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.3}, {0.1, 0, 0.3}, {0.2, 0, 0}};
  for (int i = 3; i <= 9; ++i) p.directrix.vertices.push_back(grid_vertex(i, 6));
  p.scaling.k = k;
  return p;
}

using test::Snapshot;
using test::snapshot;
using test::expect_identical;
using test::same_positions;

TEST(ModelCharline, OneCallIsOneEntryAndOneUndoStep) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  const Snapshot before = snapshot(s);
  const charline::FeatureReport report = model.apply_character_line(s, ridge());
  const Snapshot after = snapshot(s);

  ASSERT_EQ(model.size(), 1u);
  EXPECT_EQ(model.entry(0).kind, EntryKind::character_line);
  EXPECT_TRUE(model.entry(0).charline == ridge());
  EXPECT_TRUE(model.entry(0).vertices.empty());
  EXPECT_EQ(model.applied(0).state, EntryState::active);
  EXPECT_EQ(model.undo_count(), 1u);
  // The recorded edit is the moved vertices, each kept at its index.
  EXPECT_EQ(static_cast<int>(model.applied(0).edit.added_vertices.size()), report.free_nodes);
  EXPECT_GT(report.free_nodes, 10);
  EXPECT_EQ(after.sizes, before.sizes);
  EXPECT_EQ(after.loops, before.loops);
  EXPECT_FALSE(same_positions(before, after));
  for (int32_t v : model.applied(0).edit.added_vertices)
    EXPECT_NE(after.positions[3 * static_cast<std::size_t>(v) + 2], 0.0) << v;

  model.undo(s);
  expect_identical(snapshot(s), before);
  EXPECT_EQ(model.size(), 0u);
  EXPECT_EQ(model.redo_count(), 1u);
  model.redo(s);
  expect_identical(snapshot(s), after);
  ASSERT_EQ(model.size(), 1u);
  EXPECT_EQ(model.applied(0).state, EntryState::active);
}

TEST(ModelCharline, ALineThatDoesNotFitChangesNothing) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  const Snapshot before = snapshot(s);
  bspline_model::CharlineParams far = ridge();
  far.limiting = {circle(6, 6, 4, 5.0, 48)};  // 5 above the plate
  try {
    model.apply_character_line(s, far);
    FAIL() << "a limiting line far from the surface was accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("limiting.line"), std::string::npos) << error.what();
  }
  bspline_model::CharlineParams sliding = ridge();
  sliding.sliding = true;
  try {
    model.apply_character_line(s, sliding);
    FAIL() << "sliding points were accepted on a subdivision surface";
  } catch (const Error& error) {
    EXPECT_EQ(error.status(), Status::unsupported);
    EXPECT_EQ(std::string(error.what()).rfind("sliding: ", 0), 0u) << error.what();
  }
  EXPECT_FALSE(model.recording());
  EXPECT_EQ(model.undo_count(), 0u);
  expect_identical(snapshot(s), before);
}

TEST(ModelCharline, EditingAnEarlierSweepSolvesTheLineAgainOnTheNewSurface) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(s, rib(1.0)).diagnostics.empty());
  model.apply_character_line(s, ridge());
  const Snapshot before_edit = snapshot(s);

  ASSERT_TRUE(model.set_params(s, 0, rib(1.6)).empty());
  EXPECT_FALSE(model.last_edit_local());  // a later line reads the rib: regenerated, not rebuilt in place
  ASSERT_EQ(model.size(), 2u);
  EXPECT_EQ(model.applied(1).state, EntryState::active);

  subdiv::Surface scratch = flat_surface();
  FeatureModel fresh;
  ASSERT_TRUE(fresh.insert_sweep(scratch, rib(1.6)).diagnostics.empty());
  fresh.apply_character_line(scratch, ridge());
  expect_identical(snapshot(s), snapshot(scratch));
  EXPECT_FALSE(same_positions(snapshot(s), before_edit));

  model.undo(s);
  expect_identical(snapshot(s), before_edit);
  model.redo(s);
  expect_identical(snapshot(s), snapshot(scratch));
}

TEST(ModelCharline, EditingTheLineEqualsBuildingItAgainAndARefusedEditChangesNothing) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  model.apply_character_line(s, ridge(0.3));
  const Snapshot first = snapshot(s);
  ASSERT_TRUE(model.set_charline_params(s, 0, ridge(0.5)).empty());
  EXPECT_TRUE(model.entry(0).charline == ridge(0.5));

  subdiv::Surface scratch = flat_surface();
  FeatureModel fresh;
  fresh.apply_character_line(scratch, ridge(0.5));
  expect_identical(snapshot(s), snapshot(scratch));
  EXPECT_EQ(model.undo_count(), 2u);

  bspline_model::CharlineParams twisted = ridge(0.5);
  twisted.tangency = bspline_model::Tangency::target;
  twisted.twist_end = 10.0;
  const std::vector<sweep::Diagnostic> refused = model.set_charline_params(s, 0, twisted);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].parameter, "twist_start");
  expect_identical(snapshot(s), snapshot(scratch));
  EXPECT_EQ(model.undo_count(), 2u);

  EXPECT_THROW(model.set_params(s, 0, rib(1.0)), Error);  // not a sweep
  model.undo(s);
  expect_identical(snapshot(s), first);
}

TEST(ModelCharline, ALaterLineThatNoLongerFitsFailsWithDiagnosticsInsteadOfCorrupting) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  bspline_model::CharlineParams lift = ridge();
  lift.targets[0].points = {{4.7, 5.4, 2.0}, {7.3, 6.6, 2.0}};
  model.apply_character_line(s, lift);
  model.apply_character_line(s, crest(2.0));  // on top of the lifted patch
  ASSERT_EQ(model.size(), 2u);
  const Snapshot both = snapshot(s);

  bspline_model::CharlineParams low = lift;
  low.targets[0].points = {{4.7, 5.4, 0.2}, {7.3, 6.6, 0.2}};
  ASSERT_TRUE(model.set_charline_params(s, 0, low).empty());
  ASSERT_EQ(model.applied(1).state, EntryState::failed);
  ASSERT_FALSE(model.applied(1).diagnostics.empty());
  EXPECT_EQ(model.applied(1).diagnostics[0].parameter, "limiting.line");
  EXPECT_TRUE(model.applied(1).edit.added_vertices.empty());

  // The failed line is skipped: the surface is the lowered line alone.
  subdiv::Surface scratch = flat_surface();
  FeatureModel fresh;
  fresh.apply_character_line(scratch, low);
  expect_identical(snapshot(s), snapshot(scratch));

  model.undo(s);
  EXPECT_EQ(model.applied(1).state, EntryState::active);
  expect_identical(snapshot(s), both);
}

TEST(ModelCharline, TheRefinedLevelsAreUpdatedWhereTheLineMovedVertices) {
  subdiv::Surface s = flat_surface();
  s.refine(2);
  FeatureModel model;
  model.apply_character_line(s, ridge());
  ASSERT_EQ(s.refined_level(), 2);
  subdiv::Surface fresh(s.control_mesh().to_mesh_data(), s.options());
  fresh.refine(2);
  for (int32_t level = 1; level <= 2; ++level) {
    ASSERT_EQ(s.level_vertex_count(level), fresh.level_vertex_count(level));
    std::vector<double> a(3 * s.level_vertex_count(level)), b(a.size());
    s.level_positions(level, a.data());
    fresh.level_positions(level, b.data());
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-12) << "level " << level << " " << i;
  }
}

TEST(ModelCharline, TheModelFileKeepsTheLineAndReadsBackByteIdentically) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(s, rib(1.0)).diagnostics.empty());
  bspline_model::CharlineParams p = ridge();
  p.targets.push_back({{{5.0, 8.0, 0.2}, {7.0, 8.5, 0.2}}, {{5.0, 8.0, 0.0}, {7.0, 8.5, 0.0}}});
  p.tangency = bspline_model::Tangency::limiting;
  p.relaxation = 0.125;
  model.apply_character_line(s, p);
  ASSERT_EQ(model.applied(1).state, EntryState::active);

  const std::string text = model_to_text(model, s);
  EXPECT_NE(text.find("\"kind\":\"character_line\""), std::string::npos);
  EXPECT_NE(text.find("\"relaxation\":0.125"), std::string::npos);
  LoadedModel loaded = parse_model(text, "m.json");
  EXPECT_EQ(model_to_text(loaded.model, *loaded.surface), text);
  ASSERT_EQ(loaded.model.size(), 2u);
  EXPECT_EQ(loaded.model.entry(1).kind, EntryKind::character_line);
  EXPECT_TRUE(loaded.model.entry(1).charline == p);
  EXPECT_EQ(loaded.model.applied(1).state, EntryState::active);
  expect_identical(snapshot(*loaded.surface), snapshot(s));

  // Every malformed field of the line is its own error naming it.
  const auto expect_parse_error = [&](const std::string& from, const std::string& to, const std::string& message) {
    std::string bad = text;
    const std::size_t at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    try {
      parse_model(bad, "m.json");
      FAIL() << "accepted " << to;
    } catch (const Error& error) {
      EXPECT_EQ(error.status(), Status::parse_error);
      EXPECT_EQ(std::string(error.what()), message);
    }
  };
  expect_parse_error("\"relaxation\":0.125", "\"relaxation\":0.75", "m.json: features[1].relaxation: must be in [0, 0.5)");
  expect_parse_error("\"law\":\"arclength\"", "\"law\":\"straight\"",
                     "m.json: features[1].law: 'straight' is not one of uniform, arclength, curvature");
  expect_parse_error("\"target_points\":8", "\"target_points\":\"8\"", "m.json: features[1].target_points: expected an integer");
  expect_parse_error("\"targets\":[{\"points\":[[4.0,", "\"targets\":[{\"points\":[[true,",
                     "m.json: features[1].targets[0].points[0][0]: expected a number");
  expect_parse_error("\"limiting\":[", "\"limiting_lines\":[", "m.json: features[1].limiting: missing");

  // In range for the file, but not built on a subdivision surface: the entry
  // loads failed, with the reason, and the surface is the rib alone.
  std::string sliding = text;
  sliding.replace(sliding.find("\"sliding\":false"), std::strlen("\"sliding\":false"), "\"sliding\":true");
  LoadedModel failed = parse_model(sliding, "m.json");
  ASSERT_EQ(failed.model.size(), 2u);
  EXPECT_EQ(failed.model.applied(1).state, EntryState::failed);
  ASSERT_FALSE(failed.model.applied(1).diagnostics.empty());
  EXPECT_EQ(failed.model.applied(1).diagnostics[0].parameter, "sliding");
  EXPECT_EQ(model_to_text(failed.model, *failed.surface), sliding);
  subdiv::Surface rib_only = flat_surface();
  FeatureModel fresh;
  ASSERT_TRUE(fresh.insert_sweep(rib_only, rib(1.0)).diagnostics.empty());
  expect_identical(snapshot(*failed.surface), snapshot(rib_only));
}

}  // namespace
}  // namespace linea::model
