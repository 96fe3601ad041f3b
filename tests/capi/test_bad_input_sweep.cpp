// Bad input to the Sweep-like features section of linea.h (insertion, patterns, diagnostics, edits).
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "capi/bad_input_checks.h"

namespace {

using namespace linea::test;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr size_t huge = std::numeric_limits<size_t>::max();

const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
const int32_t path[] = {15, 16, 17};  // an interior row of the 6x4 grid

linea_sweep_params rib() {
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path;
  p.directrix_count = 3;
  return p;
}

// Parameter sets that every sweep call must refuse, each with the field its message names.
struct BadParams {
  linea_sweep_params params;
  const char* field;
};

std::vector<BadParams> bad_params() {
  static const double nan_section[] = {-0.3, 0, 0, 0, nan, 0.3, 0.3, 0, 0};
  static const int32_t off_mesh[] = {15, 16, 99};
  static const int32_t not_adjacent[] = {15, 17};
  std::vector<BadParams> out;
  auto add = [&](const char* field, auto change) {
    linea_sweep_params p = rib();
    change(p);
    out.push_back({p, field});
  };
  add("struct_size", [](linea_sweep_params& p) { p.struct_size = 4; });
  add("feature_class", [](linea_sweep_params& p) { std::memset(&p.feature_class, 0x55, 4); });
  add("section_kind", [](linea_sweep_params& p) { std::memset(&p.section_kind, 0xff, 4); });
  add("behaviour", [](linea_sweep_params& p) { std::memset(&p.behaviour, 0x11, 4); });
  add("section_points", [](linea_sweep_params& p) { p.section_points = nullptr; });
  add("section_points", [](linea_sweep_params& p) { p.section_point_count = huge; });
  add("directrix", [](linea_sweep_params& p) { p.directrix = nullptr; });
  add("directrix", [](linea_sweep_params& p) { p.directrix_count = huge; });
  add("portions", [](linea_sweep_params& p) { p.portion_count = 3; });
  add("directrix_curve", [](linea_sweep_params& p) { p.directrix_curve_count = 5; });
  add("section", [](linea_sweep_params& p) { p.section_points = nan_section; });
  add("k", [](linea_sweep_params& p) { p.k = nan; });
  add("k", [](linea_sweep_params& p) { p.k = -1.0; });
  add("alpha", [](linea_sweep_params& p) { p.alpha = inf; });
  add("directrix", [](linea_sweep_params& p) { p.directrix = off_mesh; });
  add("directrix", [](linea_sweep_params& p) { p.directrix = not_adjacent; p.directrix_count = 2; });
  add("crease_sharpness", [](linea_sweep_params& p) { p.crease_sharpness = nan; });
  return out;
}

TEST(BadInputSweep, ParamsInit) {
  expect_refused(linea_sweep_params_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT, "params");
  expect_refused(linea_pattern_transform_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT, "transform");
}

TEST(BadInputSweep, CheckSweep) {
  Handles h;
  linea_sweep_params p = rib();
  linea_diagnostics d = nullptr;
  expect_handles_refused(h, h.not_surfaces(), "surface",
                         [&](linea_surface s) { return linea_surface_check_sweep(s, &p, &d); });
  EXPECT_EQ(d, nullptr);
  expect_refused(linea_surface_check_sweep(h.surface, nullptr, &d), LINEA_ERROR_INVALID_ARGUMENT, "params");
  expect_refused(linea_surface_check_sweep(h.surface, &p, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "diagnostics");
  // Bad values are not a failed call of the check: they are its diagnostics.
  const uint64_t before = h.hash();
  for (const BadParams& bad : bad_params()) {
    SCOPED_TRACE(bad.field);
    d = nullptr;
    const linea_status status = linea_surface_check_sweep(h.surface, &bad.params, &d);
    if (status == LINEA_OK) {
      size_t count = 0;
      ASSERT_EQ(linea_diagnostics_count(d, &count), LINEA_OK);
      EXPECT_GT(count, 0u);
      linea_diagnostics_release(d);
    } else {
      EXPECT_EQ(status, LINEA_ERROR_INVALID_ARGUMENT);
      EXPECT_NE(std::string(linea_last_error_message()).find(bad.field), std::string::npos)
          << linea_last_error_message();
      EXPECT_EQ(d, nullptr);
    }
  }
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputSweep, InsertSweep) {
  Handles h;
  linea_sweep_params p = rib();
  linea_edit e = nullptr;
  expect_handles_refused(h, h.not_surfaces(), "surface",
                         [&](linea_surface s) { return linea_surface_insert_sweep(s, &p, &e, nullptr); });
  EXPECT_EQ(e, nullptr);
  const uint64_t before = h.hash();
  expect_refused(linea_surface_insert_sweep(h.surface, nullptr, &e, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "params");
  for (const BadParams& bad : bad_params()) {
    SCOPED_TRACE(bad.field);
    linea_diagnostics d = nullptr;
    expect_refused(linea_surface_insert_sweep(h.surface, &bad.params, &e, &d), LINEA_ERROR_INVALID_ARGUMENT,
                   bad.field);
    EXPECT_EQ(e, nullptr);
    linea_diagnostics_release(d);
    EXPECT_EQ(h.hash(), before);
  }
}

TEST(BadInputSweep, InsertSweepPattern) {
  Handles h;
  linea_sweep_params p = rib();
  // One member, so that no refusal below is about members standing too close.
  const int32_t paths[] = {15, 16, 17, 8, 9};
  const size_t counts[] = {3, 2};
  linea_edit edits[2] = {nullptr, nullptr};
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_insert_sweep_pattern(s, &p, paths, counts, nullptr, 1, edits, nullptr);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_insert_sweep_pattern(h.surface, nullptr, paths, counts, nullptr, 1, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "params");
  expect_refused(linea_surface_insert_sweep_pattern(h.surface, &p, nullptr, counts, nullptr, 1, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "directrices");
  expect_refused(linea_surface_insert_sweep_pattern(h.surface, &p, paths, nullptr, nullptr, 1, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "directrix_counts");
  for (size_t count : {size_t{0}, huge})
    expect_refused(linea_surface_insert_sweep_pattern(h.surface, &p, paths, counts, nullptr, count, edits, nullptr),
                   LINEA_ERROR_INVALID_ARGUMENT, "selection_count");
  const size_t huge_counts[] = {3, huge};
  expect_refused(linea_surface_insert_sweep_pattern(h.surface, &p, paths, huge_counts, nullptr, 2, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "directrix_counts[1]");
  const int32_t off_mesh[] = {15, 16, 1000};
  expect_refused(linea_surface_insert_sweep_pattern(h.surface, &p, off_mesh, counts, nullptr, 1, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "selections[0]");
  for (const BadParams& bad : bad_params()) {
    SCOPED_TRACE(bad.field);
    if (std::string(bad.field) == "directrix") continue;  // the pattern's paths replace params->directrix
    expect_refused(linea_surface_insert_sweep_pattern(h.surface, &bad.params, paths, counts, nullptr, 1, edits,
                                                      nullptr),
                   LINEA_ERROR_INVALID_ARGUMENT, bad.field);
  }
  EXPECT_EQ(edits[0], nullptr);
  EXPECT_EQ(edits[1], nullptr);
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputSweep, InsertSweepGeneratedPattern) {
  Handles h;
  linea_sweep_params p = rib();
  linea_pattern_transform t;
  ASSERT_EQ(linea_pattern_transform_init(&t), LINEA_OK);
  t.step[1] = 2.0;
  linea_edit edits[3] = {nullptr, nullptr, nullptr};
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_insert_sweep_generated_pattern(s, &p, 2, &t, edits, nullptr);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, nullptr, 2, &t, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "params");
  expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, &p, 2, nullptr, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "transform");
  for (int32_t count : {0, -1, std::numeric_limits<int32_t>::min()})
    expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, &p, count, &t, edits, nullptr),
                   LINEA_ERROR_INVALID_ARGUMENT, "count");
  EXPECT_NE(linea_surface_insert_sweep_generated_pattern(h.surface, &p, std::numeric_limits<int32_t>::max(), &t,
                                                         nullptr, nullptr),
            LINEA_OK);
  EXPECT_STRNE(linea_last_error_message(), "");
  linea_pattern_transform bad = t;
  bad.struct_size = 0;
  expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, &p, 2, &bad, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "transform.struct_size");
  bad = t;
  std::memset(&bad.kind, 0x3c, 4);
  expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, &p, 2, &bad, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "transform.kind");
  for (double value : {nan, inf}) {
    bad = t;
    bad.step[2] = value;
    expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, &p, 2, &bad, edits, nullptr),
                   LINEA_ERROR_INVALID_ARGUMENT, "transform");
    bad = t;
    bad.angle = value;
    expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, &p, 2, &bad, edits, nullptr),
                   LINEA_ERROR_INVALID_ARGUMENT, "transform");
  }
  // A finite step whose multiples overflow (found by fuzz_capi_calls: the
  // copies had no nearest vertex and were read at index -1).
  bad = t;
  bad.step[0] = 1.5e308;
  expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, &p, 3, &bad, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "transform");
  bad = t;
  bad.kind = LINEA_PATTERN_ROTATION;
  bad.axis_direction[2] = 0.0;
  expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, &p, 2, &bad, edits, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "axis_direction");
  for (const BadParams& b : bad_params()) {
    SCOPED_TRACE(b.field);
    expect_refused(linea_surface_insert_sweep_generated_pattern(h.surface, &b.params, 2, &t, edits, nullptr),
                   LINEA_ERROR_INVALID_ARGUMENT, b.field);
  }
  EXPECT_EQ(edits[0], nullptr);
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputSweep, Diagnostics) {
  Handles h;
  size_t count = 77;
  expect_handles_refused(h, h.not_diagnostics(), "diagnostics",
                         [&](linea_diagnostics d) { return linea_diagnostics_count(d, &count); });
  EXPECT_EQ(count, 77u);
  expect_refused(linea_diagnostics_count(h.diagnostics, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "count");
  int32_t code = -5;
  const char* parameter = nullptr;
  const char* message = nullptr;
  expect_handles_refused(h, h.not_diagnostics(), "diagnostics", [&](linea_diagnostics d) {
    return linea_diagnostics_get(d, 0, &code, &parameter, &message);
  });
  ASSERT_EQ(linea_diagnostics_count(h.diagnostics, &count), LINEA_OK);
  for (size_t index : {count, huge})
    expect_refused(linea_diagnostics_get(h.diagnostics, index, &code, &parameter, &message),
                   LINEA_ERROR_OUT_OF_RANGE, "index");
  EXPECT_EQ(code, -5);
  EXPECT_EQ(parameter, nullptr);
  // Any code gets a name; unknown ones are "unknown".
  for (int32_t c : {-1, 10000, std::numeric_limits<int32_t>::min()})
    EXPECT_STREQ(linea_diagnostic_code_name(c), "unknown");
  // Releasing something that is not a live list is a no-op.
  for (linea_diagnostics d : h.not_diagnostics()) linea_diagnostics_release(d);
  EXPECT_EQ(linea_diagnostics_count(h.diagnostics, &count), LINEA_OK);
}

TEST(BadInputSweep, Edits) {
  Handles h;
  linea_edit_summary summary;
  summary.struct_size = sizeof(summary);
  expect_handles_refused(h, h.not_edits(), "edit",
                         [&](linea_edit e) { return linea_edit_get_summary(e, &summary); });
  expect_refused(linea_edit_get_summary(h.edit, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "summary");
  summary.struct_size = 0;
  expect_refused(linea_edit_get_summary(h.edit, &summary), LINEA_ERROR_INVALID_ARGUMENT, "struct_size");
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(h.edit, &summary), LINEA_OK);
  ASSERT_GT(summary.added_vertex_count, 0u);
  ASSERT_GT(summary.removed_face_count, 0u);
  const size_t av = summary.added_vertex_count, af = summary.added_face_count;
  const size_t afv = summary.added_face_vertex_count;
  std::vector<int32_t> indices(av + af + afv, -7), sizes(af, -7), loops(afv, -7);
  std::vector<double> positions(3 * av, -7.0);
  std::vector<int32_t> rv(summary.removed_vertex_count + 1, -7), rf(summary.removed_face_count, -7);
  std::vector<int32_t> a(summary.moved_vertex_count + summary.moved_face_count + 1, -7), b(a);

  expect_handles_refused(h, h.not_edits(), "edit", [&](linea_edit e) {
    return linea_edit_removed(e, rv.data(), rv.size(), rf.data(), rf.size());
  });
  expect_refused(linea_edit_removed(h.edit, rv.data(), rv.size(), rf.data(), rf.size() - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "face_capacity");
  if (summary.removed_vertex_count > 0)
    expect_refused(linea_edit_removed(h.edit, rv.data(), summary.removed_vertex_count - 1, rf.data(), rf.size()),
                   LINEA_ERROR_BUFFER_TOO_SMALL, "vertex_capacity");

  expect_handles_refused(h, h.not_edits(), "edit", [&](linea_edit e) {
    return linea_edit_added_vertices(e, indices.data(), positions.data(), av);
  });
  expect_refused(linea_edit_added_vertices(h.edit, nullptr, positions.data(), av), LINEA_ERROR_INVALID_ARGUMENT,
                 "indices");
  expect_refused(linea_edit_added_vertices(h.edit, indices.data(), nullptr, av), LINEA_ERROR_INVALID_ARGUMENT,
                 "positions");
  expect_refused(linea_edit_added_vertices(h.edit, indices.data(), positions.data(), av - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");

  expect_handles_refused(h, h.not_edits(), "edit", [&](linea_edit e) {
    return linea_edit_added_faces(e, indices.data(), sizes.data(), af, loops.data(), afv);
  });
  expect_refused(linea_edit_added_faces(h.edit, nullptr, sizes.data(), af, loops.data(), afv),
                 LINEA_ERROR_INVALID_ARGUMENT, "indices");
  expect_refused(linea_edit_added_faces(h.edit, indices.data(), nullptr, af, loops.data(), afv),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_sizes");
  expect_refused(linea_edit_added_faces(h.edit, indices.data(), sizes.data(), af, nullptr, afv),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_vertices");
  expect_refused(linea_edit_added_faces(h.edit, indices.data(), sizes.data(), af - 1, loops.data(), afv),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "face_capacity");
  expect_refused(linea_edit_added_faces(h.edit, indices.data(), sizes.data(), af, loops.data(), afv - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "face_vertex_capacity");

  expect_handles_refused(h, h.not_edits(), "edit", [&](linea_edit e) {
    return linea_edit_moved(e, a.data(), b.data(), a.size(), a.data(), b.data(), a.size());
  });
  if (summary.moved_vertex_count > 0)
    expect_refused(linea_edit_moved(h.edit, a.data(), b.data(), summary.moved_vertex_count - 1, nullptr, nullptr, 0),
                   LINEA_ERROR_BUFFER_TOO_SMALL, "vertex_capacity");
  if (summary.moved_face_count > 0)
    expect_refused(linea_edit_moved(h.edit, nullptr, nullptr, 0, a.data(), b.data(), summary.moved_face_count - 1),
                   LINEA_ERROR_BUFFER_TOO_SMALL, "face_capacity");
  // Nothing was written by any failed call.
  EXPECT_EQ(indices[0], -7);
  EXPECT_EQ(positions[0], -7.0);
  EXPECT_EQ(rf[0], -7);
  EXPECT_EQ(a[0], -7);
  for (linea_edit e : h.not_edits()) linea_edit_release(e);
  EXPECT_EQ(linea_edit_get_summary(h.edit, &summary), LINEA_OK);
}

}  // namespace
