// C API tests of sweep features: insertion, the topology edit applied by a host, diagnostics, bad input.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "support/test_meshes.h"

namespace {

using linea::test::TestMesh;

constexpr int nx = 10, ny = 6;

linea_surface make_grid() {
  const TestMesh m = linea::test::grid(nx, ny, [](int i, int j) { return 0.02 * i * j; });
  linea_surface s = nullptr;
  EXPECT_EQ(linea_surface_create(nullptr, m.positions.data(), m.vertex_count(), m.face_sizes.data(),
                                 m.face_sizes.size(), m.face_vertices.data(), m.face_vertices.size(), &s),
            LINEA_OK);
  return s;
}

// A host's own mesh: arrays it keeps and edits in place.
struct HostMesh {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::vector<int32_t>> faces;
};

HostMesh read_level0(linea_surface s) {
  size_t nv = 0, nf = 0, nfv = 0;
  EXPECT_EQ(linea_surface_level_counts(s, 0, &nv, &nf, &nfv), LINEA_OK);
  std::vector<double> p(3 * nv);
  std::vector<int32_t> sizes(nf), verts(nfv);
  linea_surface_level_positions(s, 0, p.data(), nv);
  linea_surface_level_faces(s, 0, sizes.data(), nf, verts.data(), nfv);
  HostMesh h;
  for (size_t v = 0; v < nv; ++v) h.positions.push_back({p[3 * v], p[3 * v + 1], p[3 * v + 2]});
  size_t offset = 0;
  for (size_t f = 0; f < nf; ++f) {
    h.faces.emplace_back(verts.begin() + offset, verts.begin() + offset + sizes[f]);
    offset += sizes[f];
  }
  return h;
}

// Applies a linea_edit to the host's arrays, as docs/c-api.md tells a host to.
void apply(HostMesh& h, linea_edit e) {
  linea_edit_summary s;
  s.struct_size = sizeof(s);
  ASSERT_EQ(linea_edit_get_summary(e, &s), LINEA_OK);
  std::vector<int32_t> vfrom(s.moved_vertex_count), vto(s.moved_vertex_count);
  std::vector<int32_t> ffrom(s.moved_face_count), fto(s.moved_face_count);
  ASSERT_EQ(linea_edit_moved(e, vfrom.data(), vto.data(), vfrom.size(), ffrom.data(), fto.data(), ffrom.size()),
            LINEA_OK);
  std::vector<int32_t> added_v(s.added_vertex_count), added_f(s.added_face_count);
  std::vector<double> added_p(3 * s.added_vertex_count);
  std::vector<int32_t> sizes(s.added_face_count), loops(s.added_face_vertex_count);
  ASSERT_EQ(linea_edit_added_vertices(e, added_v.data(), added_p.data(), added_v.size()), LINEA_OK);
  ASSERT_EQ(linea_edit_added_faces(e, added_f.data(), sizes.data(), sizes.size(), loops.data(), loops.size()),
            LINEA_OK);
  std::vector<int32_t> removed_v(s.removed_vertex_count), removed_f(s.removed_face_count);
  ASSERT_EQ(linea_edit_removed(e, removed_v.data(), removed_v.size(), removed_f.data(), removed_f.size()), LINEA_OK);
  std::vector<bool> vertex_removed(h.positions.size(), false), face_removed(h.faces.size(), false);
  for (int32_t v : removed_v) vertex_removed[v] = true;
  for (int32_t f : removed_f) face_removed[f] = true;
  // A kept element keeps its index unless it moved; added ones take theirs.
  std::map<int32_t, int32_t> vertex_to, face_to;
  for (size_t i = 0; i < vfrom.size(); ++i) vertex_to[vfrom[i]] = vto[i];
  for (size_t i = 0; i < ffrom.size(); ++i) face_to[ffrom[i]] = fto[i];
  auto renamed = [&](int32_t v) { return vertex_to.count(v) ? vertex_to[v] : v; };
  HostMesh out;
  out.positions.resize(s.vertices_after);
  out.faces.resize(s.faces_after);
  for (size_t v = 0; v < h.positions.size(); ++v)
    if (!vertex_removed[v]) out.positions[renamed(static_cast<int32_t>(v))] = h.positions[v];
  for (size_t i = 0; i < added_v.size(); ++i)
    out.positions[added_v[i]] = {added_p[3 * i], added_p[3 * i + 1], added_p[3 * i + 2]};
  for (size_t f = 0; f < h.faces.size(); ++f) {
    if (face_removed[f]) continue;
    std::vector<int32_t> loop = h.faces[f];
    for (auto& v : loop) v = renamed(v);
    out.faces[face_to.count(f) ? face_to[f] : static_cast<int32_t>(f)] = loop;
  }
  size_t offset = 0;
  for (size_t i = 0; i < added_f.size(); ++i) {
    out.faces[added_f[i]].assign(loops.begin() + offset, loops.begin() + offset + sizes[i]);
    offset += sizes[i];
  }
  h = out;
}

TEST(SweepApi, HostAppliesTheEditAndGetsTheSameMesh) {
  linea_surface s = make_grid();
  HostMesh host = read_level0(s);
  linea_sweep_params p;
  ASSERT_EQ(linea_sweep_params_init(&p), LINEA_OK);
  const double section[] = {-0.3, 0, 0, -0.15, 0, 0.4, 0.15, 0, 0.4, 0.3, 0, 0};
  std::vector<int32_t> path;
  for (int i = 2; i <= 7; ++i) path.push_back(3 * (nx + 1) + i);
  p.section_points = section;
  p.section_point_count = 4;
  p.directrix = path.data();
  p.directrix_count = path.size();
  linea_edit edit = nullptr;
  linea_diagnostics diagnostics = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(s, &p, &edit, &diagnostics), LINEA_OK) << linea_last_error_message();
  size_t count = 99;
  ASSERT_EQ(linea_diagnostics_count(diagnostics, &count), LINEA_OK);
  EXPECT_EQ(count, 0u);
  linea_edit_summary summary;
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  EXPECT_EQ(summary.removed_vertex_count, 6u);
  EXPECT_EQ(summary.added_vertex_count, 24u);
  EXPECT_EQ(summary.influence_face_count, 14u);
  EXPECT_EQ(summary.vertices_after, summary.vertices_before - 6 + 24);

  apply(host, edit);
  const HostMesh library = read_level0(s);
  EXPECT_EQ(host.faces, library.faces);
  EXPECT_EQ(host.positions, library.positions);  // bit for bit
  // The surface refines and stays one closed-boundary patch.
  ASSERT_EQ(linea_surface_refine(s, 2), LINEA_OK);
  linea_surface_info info;
  info.struct_size = sizeof(info);
  ASSERT_EQ(linea_surface_get_info(s, &info), LINEA_OK);
  EXPECT_EQ(info.euler_characteristic, 1);
  EXPECT_EQ(info.boundary_loop_count, 1u);
  linea_edit_release(edit);
  linea_diagnostics_release(diagnostics);
  linea_surface_release(s);
}

std::string digest(linea_surface s) {
  const HostMesh h = read_level0(s);
  std::string out;
  for (const auto& p : h.positions) out.append(reinterpret_cast<const char*>(p.data()), sizeof(p));
  for (const auto& f : h.faces)
    for (int32_t v : f) out += std::to_string(v) + ",";
  return out;
}

TEST(SweepApi, EveryFailedCheckIsListedAndNothingChanges) {
  linea_surface s = make_grid();
  const std::string before = digest(s);
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  const double section[] = {-0.3, 0, 0, -0.15, 0, NAN, 0.3, 0, 0};
  const int32_t path[] = {35, 36, 38, 38};
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path;
  p.directrix_count = 4;
  p.k = -2;
  p.alpha = 0;
  linea_edit edit = nullptr;
  linea_diagnostics diagnostics = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, &edit, &diagnostics), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("more; see the diagnostics"), std::string::npos);
  EXPECT_EQ(edit, nullptr);
  size_t count = 0;
  ASSERT_EQ(linea_diagnostics_count(diagnostics, &count), LINEA_OK);
  EXPECT_GE(count, 5u);
  std::map<std::string, std::string> by_code;
  for (size_t i = 0; i < count; ++i) {
    int32_t code = -1;
    const char* parameter = nullptr;
    const char* message = nullptr;
    ASSERT_EQ(linea_diagnostics_get(diagnostics, i, &code, &parameter, &message), LINEA_OK);
    by_code[linea_diagnostic_code_name(code)] = parameter;
    EXPECT_GT(std::string(message).size(), 10u);
  }
  EXPECT_EQ(by_code["negative_scale"], "k");
  EXPECT_EQ(by_code["alpha_not_positive"], "alpha");
  EXPECT_EQ(by_code["non_finite_value"], "section[1]");
  EXPECT_TRUE(by_code.count("directrix_not_connected"));
  EXPECT_TRUE(by_code.count("directrix_repeats_vertex"));
  EXPECT_EQ(linea_diagnostics_get(diagnostics, count, nullptr, nullptr, nullptr), LINEA_ERROR_OUT_OF_RANGE);
  EXPECT_STREQ(linea_diagnostic_code_name(12345), "unknown");
  EXPECT_EQ(digest(s), before);

  // check_sweep reports the same without touching anything.
  linea_diagnostics checked = nullptr;
  ASSERT_EQ(linea_surface_check_sweep(s, &p, &checked), LINEA_OK);
  size_t checked_count = 0;
  linea_diagnostics_count(checked, &checked_count);
  EXPECT_EQ(checked_count, count);
  linea_diagnostics_release(checked);
  linea_diagnostics_release(diagnostics);
  linea_surface_release(s);
}

TEST(SweepApi, BadArgumentsAndHandles) {
  linea_surface s = make_grid();
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  linea_diagnostics d = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep(s, nullptr, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  p.struct_size = 8;
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("params.struct_size"), std::string::npos);
  linea_sweep_params_init(&p);
  p.feature_class = static_cast<linea_feature_class>(42);
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("params.feature_class"), std::string::npos);
  linea_sweep_params_init(&p);
  p.behaviour = static_cast<linea_behaviour>(-1);
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  linea_sweep_params_init(&p);
  p.section_kind = static_cast<linea_section_kind>(9);
  EXPECT_EQ(linea_surface_check_sweep(s, &p, &d), LINEA_ERROR_INVALID_ARGUMENT);
  linea_sweep_params_init(&p);
  p.directrix_count = 3;  // with a NULL array
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("params.directrix"), std::string::npos);
  linea_sweep_params_init(&p);
  p.section_point_count = 2;
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(linea_surface_check_sweep(s, &p, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(linea_sweep_params_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(d, nullptr);

  // A handle of the wrong kind is named as such.
  linea_sweep_params_init(&p);
  ASSERT_EQ(linea_surface_check_sweep(s, &p, &d), LINEA_OK);
  EXPECT_EQ(linea_surface_refine(reinterpret_cast<linea_surface>(d), 1), LINEA_ERROR_INVALID_HANDLE);
  EXPECT_NE(std::string(linea_last_error_message()).find("is a linea_diagnostics"), std::string::npos);
  size_t n = 0;
  EXPECT_EQ(linea_diagnostics_count(reinterpret_cast<linea_diagnostics>(s), &n), LINEA_ERROR_INVALID_HANDLE);
  EXPECT_EQ(linea_diagnostics_count(d, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  linea_edit_summary summary;
  summary.struct_size = sizeof(summary);
  EXPECT_EQ(linea_edit_get_summary(nullptr, &summary), LINEA_ERROR_INVALID_HANDLE);
  EXPECT_EQ(linea_edit_removed(reinterpret_cast<linea_edit>(d), nullptr, 0, nullptr, 0), LINEA_ERROR_INVALID_HANDLE);
  linea_diagnostics_release(d);
  linea_diagnostics_release(d);  // twice: answered, not a crash
  linea_edit_release(nullptr);
  linea_surface_release(s);
}

TEST(SweepApi, EditBuffersTooSmall) {
  linea_surface s = make_grid();
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  const double section[] = {-0.3, 0, 0, -0.15, 0, 0.4, 0.15, 0, 0.4, 0.3, 0, 0};
  const int32_t path[] = {35, 36, 37, 38};
  p.section_points = section;
  p.section_point_count = 4;
  p.directrix = path;
  p.directrix_count = 4;
  p.feature_class = LINEA_FEATURE_GROOVE;
  p.crease_sharpness = 2.0;
  linea_edit e = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(s, &p, &e, nullptr), LINEA_OK) << linea_last_error_message();
  std::vector<int32_t> idx(100, -5);
  std::vector<double> pos(300);
  EXPECT_EQ(linea_edit_added_vertices(e, idx.data(), pos.data(), 3), LINEA_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(idx[0], -5);
  EXPECT_EQ(linea_edit_removed(e, idx.data(), 1, nullptr, 0), LINEA_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(linea_edit_added_faces(e, idx.data(), idx.data(), 1, idx.data(), 100), LINEA_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(linea_edit_added_vertices(e, nullptr, pos.data(), 100), LINEA_ERROR_INVALID_ARGUMENT);
  linea_edit_summary summary;
  summary.struct_size = 4;
  EXPECT_EQ(linea_edit_get_summary(e, &summary), LINEA_ERROR_INVALID_ARGUMENT);
  // The groove's boundary is creased on the surface.
  size_t creases = 0;
  ASSERT_EQ(linea_surface_level_crease_count(s, 0, &creases), LINEA_OK);
  EXPECT_EQ(creases, 2u * 3 + 4);
  linea_edit_release(e);
  linea_surface_release(s);
}

}  // namespace

namespace {

TEST(SweepApi, PatternOfGroovesAllOrNothing) {
  linea_surface s = make_grid();
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  const double section[] = {-0.3, 0, 0, -0.15, 0, 0.2, 0.15, 0, 0.2, 0.3, 0, 0};
  p.section_points = section;
  p.section_point_count = 4;
  p.feature_class = LINEA_FEATURE_GROOVE;
  // Two short paths along rows 1 and 5: neither changes a face the other stands on.
  const int32_t paths[] = {1 * (nx + 1) + 2, 1 * (nx + 1) + 3, 1 * (nx + 1) + 4,
                           5 * (nx + 1) + 5, 5 * (nx + 1) + 6, 5 * (nx + 1) + 7};
  const size_t counts[] = {3, 3};
  linea_edit edits[2] = {nullptr, nullptr};
  ASSERT_EQ(linea_surface_insert_sweep_pattern(s, &p, paths, counts, nullptr, 2, edits, nullptr), LINEA_OK)
      << linea_last_error_message();
  for (linea_edit e : edits) {
    linea_edit_summary summary;
    summary.struct_size = sizeof(summary);
    ASSERT_EQ(linea_edit_get_summary(e, &summary), LINEA_OK);
    EXPECT_EQ(summary.added_vertex_count, 12u);
    linea_edit_release(e);
  }
  // Two members too close: refused as a whole, nothing changes.
  const std::string before = digest(s);
  const int32_t close[] = {3 * (nx + 1) + 2, 3 * (nx + 1) + 3, 4 * (nx + 1) + 2, 4 * (nx + 1) + 3};
  const size_t close_counts[] = {2, 2};
  linea_diagnostics d = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep_pattern(s, &p, close, close_counts, nullptr, 2, nullptr, &d),
            LINEA_ERROR_INVALID_ARGUMENT);
  const char* parameter = nullptr;
  ASSERT_EQ(linea_diagnostics_get(d, 0, nullptr, &parameter, nullptr), LINEA_OK);
  EXPECT_EQ(std::string(parameter), "selections[0].directrix");
  EXPECT_EQ(digest(s), before);
  linea_diagnostics_release(d);
  EXPECT_EQ(linea_surface_insert_sweep_pattern(s, &p, close, close_counts, nullptr, 0, nullptr, nullptr),
            LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(linea_surface_insert_sweep_pattern(s, &p, nullptr, close_counts, nullptr, 2, nullptr, nullptr),
            LINEA_ERROR_INVALID_ARGUMENT);
  linea_surface_release(s);
}

}  // namespace

namespace {

TEST(SweepApi, DirectrixGivenAsACurveNearTheSurface) {
  linea_surface s = make_grid();
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  const double section[] = {-0.3, 0, 0, -0.15, 0, 0.3, 0.15, 0, 0.3, 0.3, 0, 0};
  p.section_points = section;
  p.section_point_count = 4;
  // Along row 3, a little off the mesh: snapped onto the row's vertices 2..7.
  const double curve[] = {2.1, 3.05, 0.2, 4.5, 2.95, 0.3, 7.0, 3.1, 0.45};
  p.directrix_curve = curve;
  p.directrix_curve_count = 3;
  p.snap_tolerance = 0.4;
  linea_edit e = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(s, &p, &e, nullptr), LINEA_OK) << linea_last_error_message();
  std::vector<int32_t> removed(6);
  ASSERT_EQ(linea_edit_removed(e, removed.data(), removed.size(), nullptr, 0), LINEA_OK);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(removed[i], 3 * (nx + 1) + 2 + i);
  linea_edit_release(e);
  // Too far from every edge path: a diagnostic, nothing changes.
  const std::string before = digest(s);
  const double far[] = {2, 1, 5, 6, 1, 5};
  p.directrix_curve = far;
  p.directrix_curve_count = 2;
  linea_diagnostics d = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, &d), LINEA_ERROR_INVALID_ARGUMENT);
  const char* parameter = nullptr;
  ASSERT_EQ(linea_diagnostics_get(d, 0, nullptr, &parameter, nullptr), LINEA_OK);
  EXPECT_STREQ(parameter, "directrix_curve");
  EXPECT_EQ(digest(s), before);
  linea_diagnostics_release(d);
  p.directrix_curve = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  linea_surface_release(s);
}

}  // namespace

namespace {

TEST(SweepApi, GeneratedPatternTranslatedAlongTheGrid) {
  linea_surface s = make_grid();
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  const double section[] = {-0.3, 0, 0, -0.15, 0, 0.2, 0.15, 0, 0.2, 0.3, 0, 0};
  p.section_points = section;
  p.section_point_count = 4;
  p.feature_class = LINEA_FEATURE_BUMP;
  const int32_t base[] = {1 * (nx + 1) + 1, 1 * (nx + 1) + 2, 1 * (nx + 1) + 3};
  p.directrix = base;
  p.directrix_count = 3;
  linea_pattern_transform t;
  ASSERT_EQ(linea_pattern_transform_init(&t), LINEA_OK);
  t.step[0] = 5.0;  // two bumps along row 1, five edges apart
  linea_edit edits[2] = {nullptr, nullptr};
  ASSERT_EQ(linea_surface_insert_sweep_generated_pattern(s, &p, 2, &t, edits, nullptr), LINEA_OK)
      << linea_last_error_message();
  for (int k = 0; k < 2; ++k) {
    int32_t removed = -1;
    ASSERT_EQ(linea_edit_removed(edits[k], &removed, 1, nullptr, 0), LINEA_OK);
    EXPECT_EQ(removed, 1 * (nx + 1) + 2 + 5 * k);  // the middle vertex of each copy
    linea_edit_release(edits[k]);
  }
  // A copy that falls between the edges: refused as a whole, the member named.
  const std::string before = digest(s);
  t.step[0] = 0.5;
  t.step[1] = 0.5;
  linea_diagnostics d = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep_generated_pattern(s, &p, 2, &t, nullptr, &d), LINEA_ERROR_INVALID_ARGUMENT);
  const char* parameter = nullptr;
  ASSERT_EQ(linea_diagnostics_get(d, 0, nullptr, &parameter, nullptr), LINEA_OK);
  EXPECT_STREQ(parameter, "pattern.member[1]");
  linea_diagnostics_release(d);
  EXPECT_EQ(digest(s), before);
  t.kind = static_cast<linea_pattern_kind>(7);
  EXPECT_EQ(linea_surface_insert_sweep_generated_pattern(s, &p, 2, &t, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  linea_pattern_transform_init(&t);
  t.angle = NAN;
  EXPECT_EQ(linea_surface_insert_sweep_generated_pattern(s, &p, 2, &t, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(linea_surface_insert_sweep_generated_pattern(s, &p, 0, &t, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(linea_surface_insert_sweep_generated_pattern(s, &p, 2, nullptr, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(linea_pattern_transform_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(digest(s), before);
  linea_surface_release(s);
}

}  // namespace
