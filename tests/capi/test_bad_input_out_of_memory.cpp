// Out of memory in the middle of a call: LINEA_ERROR_OUT_OF_MEMORY and every handle bit-identical, for every allocation.
//
// This executable replaces the global operator new (liblinea.so and the
// libraries it uses take it from here, as from any host) with one that can
// be told to fail its Nth allocation. Each test runs an operation with N =
// 1, 2, 3, ... until the operation no longer reaches an N-th allocation and
// succeeds; every failed attempt must answer LINEA_ERROR_OUT_OF_MEMORY with a
// message and leave the handles exactly as they were.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

#include "capi/bad_input_checks.h"
#include "support/allocation_failures.h"

namespace {

using namespace linea::test;

// The surface and its history (features, undo and redo steps): what a failed
// call must leave as it was.
uint64_t surface_and_history_hash(linea_surface s) {
  size_t features = 0, undo = 0, redo = 0;
  linea_surface_feature_count(s, &features);
  linea_surface_undo_count(s, &undo, &redo);
  return surface_hash(s) ^ (features * 0x9e3779b97f4a7c15ULL) ^ (undo << 20) ^ (redo << 40);
}

// The edit handle's added positions and loops, made before the surface
// changed, must be what the surface holds at those indices after it. A
// pattern member's counts after it are those before the next member (`last`: none).
void expect_edit_matches_surface(linea_edit edit, linea_surface s, bool last = true) {
  linea_edit_summary summary;
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  ASSERT_GT(summary.added_vertex_count, 0u);
  std::vector<int32_t> added(summary.added_vertex_count), faces(summary.added_face_count),
      sizes(summary.added_face_count), loops(summary.added_face_vertex_count);
  std::vector<double> positions(3 * summary.added_vertex_count);
  ASSERT_EQ(linea_edit_added_vertices(edit, added.data(), positions.data(), added.size()), LINEA_OK);
  ASSERT_EQ(linea_edit_added_faces(edit, faces.data(), sizes.data(), faces.size(), loops.data(), loops.size()),
            LINEA_OK);
  size_t nv = 0, nf = 0, nfv = 0;
  ASSERT_EQ(linea_surface_level_counts(s, 0, &nv, &nf, &nfv), LINEA_OK);
  if (last) {
    ASSERT_EQ(nv, summary.vertices_after);
    ASSERT_EQ(nf, summary.faces_after);
  }
  for (int32_t v : added) ASSERT_LT(static_cast<size_t>(v), nv);
  for (int32_t f : faces) ASSERT_LT(static_cast<size_t>(f), nf);
  std::vector<double> mesh_positions(3 * nv);
  std::vector<int32_t> mesh_sizes(nf), mesh_loops(nfv);
  ASSERT_EQ(linea_surface_level_positions(s, 0, mesh_positions.data(), nv), LINEA_OK);
  ASSERT_EQ(linea_surface_level_faces(s, 0, mesh_sizes.data(), nf, mesh_loops.data(), nfv), LINEA_OK);
  for (size_t t = 0; t < added.size(); ++t)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(positions[3 * t + c], mesh_positions[3 * static_cast<size_t>(added[t]) + c]);
  std::vector<size_t> first(nf + 1, 0);
  for (size_t f = 0; f < nf; ++f) first[f + 1] = first[f] + static_cast<size_t>(mesh_sizes[f]);
  size_t at = 0;
  for (size_t t = 0; t < faces.size(); ++t) {
    const auto f = static_cast<size_t>(faces[t]);
    ASSERT_EQ(sizes[t], mesh_sizes[f]) << "added face " << t;
    for (int32_t k = 0; k < sizes[t]; ++k) EXPECT_EQ(loops[at + k], mesh_loops[first[f] + k]) << "added face " << t;
    at += static_cast<size_t>(sizes[t]);
  }
}

TEST(OutOfMemory, TheInjectionReachesTheLibrary) {
  linea_surface s = create(cube());
  allocations = 0;
  fail_at = 1;
  const linea_status status = linea_surface_refine(s, 1);
  fail_at = 0;
  EXPECT_EQ(status, LINEA_ERROR_OUT_OF_MEMORY);
  linea_surface_release(s);
}

// A call that fails for another reason must still answer when the memory runs
// out while its message is being written (the firewall's handlers used to
// build a std::string, and a bad_alloc there escaped noexcept: std::terminate).
TEST(OutOfMemory, AFailedCallsMessageNeedsNoMemory) {
  linea_surface s = create(cube());
  const uint64_t before = surface_hash(s);
  for (long n = 1;; ++n) {
    allocations = 0;
    fail_at = n;
    const linea_status status = linea_surface_set_vertex_sharpness(s, 123456, 1.0);
    const bool fired = allocations >= n;
    fail_at = 0;
    EXPECT_TRUE(status == LINEA_ERROR_OUT_OF_MEMORY || status == LINEA_ERROR_OUT_OF_RANGE ||
                status == LINEA_ERROR_INVALID_ARGUMENT)
        << linea_status_name(status);
    EXPECT_STRNE(linea_last_error_message(), "");
    if (!fired) {
      EXPECT_NE(std::string(linea_last_error_message()).find("123456"), std::string::npos);
      break;
    }
  }
  EXPECT_EQ(surface_hash(s), before);
  linea_surface_release(s);
}

TEST(OutOfMemory, Create) {
  const TestMesh m = grid(4, 3, [](int i, int j) { return 0.1 * i * j; });
  linea_surface s = nullptr;
  const int reached = fail_every_allocation(
      [&] {
        return linea_surface_create(nullptr, m.positions.data(), m.vertex_count(), m.face_sizes.data(),
                                    m.face_sizes.size(), m.face_vertices.data(), m.face_vertices.size(), &s);
      },
      [&] { return reinterpret_cast<uintptr_t>(s); });
  EXPECT_GT(reached, 0);
  linea_surface_release(s);
}

TEST(OutOfMemory, RefineAndClone) {
  linea_surface s = create(grid(4, 3, [](int i, int j) { return 0.1 * i * j; }));
  ASSERT_EQ(linea_surface_set_edge_sharpness(s, 6, 7, 2.0), LINEA_OK);
  EXPECT_GT(fail_every_allocation([&] { return linea_surface_refine(s, 2); }, [&] { return surface_hash(s); },
                                  true),
            0);
  linea_surface copy = nullptr;
  EXPECT_GT(fail_every_allocation([&] { return linea_surface_clone(s, &copy); },
                                  [&] { return surface_hash(s) ^ reinterpret_cast<uintptr_t>(copy); }, true),
            0);
  EXPECT_EQ(surface_hash(copy), surface_hash(s));
  linea_surface_release(copy);
  linea_surface_release(s);
}

// ControlMesh::replace_region makes every allocation before its first change,
// so an insertion that runs out of memory leaves the surface, its levels and
// its history as they were (unit.SweepOutOfMemory.* follow the core alone).
// The first N that no longer fails the call is one the feature model absorbs
// after the commit (its id table, rebuilt when next needed).
TEST(OutOfMemory, InsertSweep) {
  linea_surface s = create(grid(6, 4, [](int i, int j) { return 0.05 * i * j; }));
  ASSERT_EQ(linea_surface_refine(s, 1), LINEA_OK);
  const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
  const int32_t path[] = {15, 16, 17};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path;
  p.directrix_count = 3;
  p.crease_sharpness = 1.0;
  linea_edit edit = nullptr;
  linea_diagnostics d = nullptr;
  const int reached = fail_every_allocation(
      [&] { return linea_surface_insert_sweep(s, &p, &edit, &d); },
      [&] { return surface_and_history_hash(s) ^ reinterpret_cast<uintptr_t>(edit) ^ reinterpret_cast<uintptr_t>(d); },
      true);  // the insertion evaluates limit normals (OpenSubdiv)
  EXPECT_GT(reached, 10);
  expect_edit_matches_surface(edit, s);
  linea_edit_release(edit);
  linea_diagnostics_release(d);
  linea_surface_release(s);
}

// Every allocation of the call, each on a fresh copy of the surface, also those
// after the first one the feature model absorbs (its id table, rebuilt when
// next needed): a call that answers OUT_OF_MEMORY must have changed nothing,
// and one that answers OK must hand out its edit and diagnostics. The edit
// and diagnostics handles are made and registered before the surface changes.
// `call` inserts into the copy it is given and returns its status; `check`
// looks at the edits of a successful call.
template <typename Call, typename Check>
void fail_every_allocation_on_a_fresh_copy(linea_surface base, long max_absorbed, Call call, Check check) {
  const LeaksIgnored ignored(true);  // the calls evaluate limit surfaces (OpenSubdiv)
  auto attempt = [&](long fail, bool checked) {
    linea_surface s = nullptr;
    EXPECT_EQ(linea_surface_clone(base, &s), LINEA_OK);
    const uint64_t before = surface_and_history_hash(s);
    allocations = 0;
    fail_at = fail;
    const linea_status status = call(s);
    fail_at = 0;
    if (status == LINEA_OK) {
      EXPECT_NE(surface_and_history_hash(s), before) << "allocation " << fail;
      if (checked) check(s);
    } else {
      EXPECT_EQ(status, LINEA_ERROR_OUT_OF_MEMORY) << "allocation " << fail << ": " << linea_last_error_message();
      EXPECT_EQ(surface_and_history_hash(s), before) << "allocation " << fail << " failed and the surface changed";
    }
    linea_surface_release(s);
    return status;
  };
  ASSERT_EQ(attempt(1L << 40, true), LINEA_OK);  // counts the call's allocations
  const long total = allocations;
  ASSERT_GT(total, 100);
  long succeeded = 0;
  for (long n = 1; n <= total && !::testing::Test::HasFailure(); ++n)
    if (attempt(n, true) == LINEA_OK) ++succeeded;
  // Only the id table's update may be absorbed: a handful of allocations a
  // member, one per vertex for a level-k insertion (whose edit renames them all).
  EXPECT_LE(succeeded, max_absorbed) << "of " << total;
}

TEST(OutOfMemory, InsertSweepEveryAllocationOnAFreshCopy) {
  linea_surface base = create(grid(6, 4, [](int i, int j) { return 0.05 * i * j; }));
  // A recorded history first, so that the id table is in use.
  const double moved[] = {0.0, 0.0, 0.01};
  ASSERT_EQ(linea_surface_move_vertex(base, 0, moved), LINEA_OK);
  const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
  const int32_t path[] = {15, 16, 17};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path;
  p.directrix_count = 3;
  linea_edit edit = nullptr;
  linea_diagnostics d = nullptr;
  fail_every_allocation_on_a_fresh_copy(
      base, 12,
      [&](linea_surface s) {
        edit = nullptr;
        d = nullptr;
        return linea_surface_insert_sweep(s, &p, &edit, &d);
      },
      [&](linea_surface s) {
        expect_edit_matches_surface(edit, s);
        size_t count = 1;
        EXPECT_EQ(linea_diagnostics_count(d, &count), LINEA_OK);
        EXPECT_EQ(count, 0u);
        linea_edit_release(edit);
        linea_diagnostics_release(d);
      });
  linea_surface_release(base);
}

// Editing a feature's parameters: the diagnostics handle is made before the
// edit, so an OUT_OF_MEMORY answer means nothing changed. Some allocations
// after the commit (the id table, as for an insertion) are absorbed.
TEST(OutOfMemory, FeatureSetParamsEveryAllocationOnAFreshCopy) {
  linea_surface base = create(grid(6, 4, [](int i, int j) { return 0.05 * i * j; }));
  const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
  const int32_t path[] = {15, 16, 17};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path;
  p.directrix_count = 3;
  ASSERT_EQ(linea_surface_insert_sweep(base, &p, nullptr, nullptr), LINEA_OK);
  p.k = 1.5;  // a bit higher: the edit a stylist makes most
  linea_diagnostics d = nullptr;
  fail_every_allocation_on_a_fresh_copy(
      base, 1000,
      [&](linea_surface s) {
        d = nullptr;
        return linea_surface_feature_set_params(s, 0, &p, &d);
      },
      [&](linea_surface) {
        size_t count = 1;
        EXPECT_EQ(linea_diagnostics_count(d, &count), LINEA_OK);
        EXPECT_EQ(count, 0u);
        linea_diagnostics_release(d);
      });
  linea_surface_release(base);
}

// The first insertion of a surface starts its history (the base is kept):
// every allocation of that too.
TEST(OutOfMemory, FirstInsertSweepEveryAllocationOnAFreshCopy) {
  linea_surface base = create(grid(6, 4, [](int i, int j) { return 0.05 * i * j; }));
  const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
  const int32_t path[] = {15, 16, 17};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path;
  p.directrix_count = 3;
  linea_edit edit = nullptr;
  fail_every_allocation_on_a_fresh_copy(
      base, 12,
      [&](linea_surface s) {
        edit = nullptr;
        return linea_surface_insert_sweep(s, &p, &edit, nullptr);
      },
      [&](linea_surface s) {
        expect_edit_matches_surface(edit, s);
        linea_edit_release(edit);
      });
  linea_surface_release(base);
}

// An insertion at level 1 builds its whole new surface aside and moves it in.
// It refines, so OpenSubdiv's leaks on failure are kept from LeakSanitizer.
TEST(OutOfMemory, LevelOneInsertSweepEveryAllocationOnAFreshCopy) {
  const LeaksIgnored ignored(true);
  linea_surface base = create(flat_grid(4, 2));
  ASSERT_EQ(linea_surface_refine(base, 1), LINEA_OK);
  const int32_t control_path[] = {6, 7, 8};
  size_t count = 0;
  ASSERT_EQ(linea_surface_level_path(base, 1, control_path, 3, 0, nullptr, 0, &count), LINEA_OK);
  std::vector<int32_t> path(count);
  ASSERT_EQ(linea_surface_level_path(base, 1, control_path, 3, 0, path.data(), path.size(), &count), LINEA_OK);
  const double section[] = {-0.2, 0, 0, 0, 0, 0.2, 0.2, 0, 0};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path.data();
  p.directrix_count = path.size();
  p.insertion_level = 1;
  linea_edit edit = nullptr;
  fail_every_allocation_on_a_fresh_copy(
      base, 100,
      [&](linea_surface s) {
        edit = nullptr;
        return linea_surface_insert_sweep(s, &p, &edit, nullptr);
      },
      [&](linea_surface s) {
        expect_edit_matches_surface(edit, s);
        linea_edit_release(edit);
      });
  linea_surface_release(base);
}

// The same for a pattern (two ribs as one edit) and a generated pattern.
TEST(OutOfMemory, InsertSweepPatternEveryAllocationOnAFreshCopy) {
  linea_surface base = create(grid(10, 4, [](int i, int j) { return 0.05 * i * j; }));
  const double moved[] = {0.0, 0.0, 0.01};
  ASSERT_EQ(linea_surface_move_vertex(base, 0, moved), LINEA_OK);
  const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
  const int32_t paths[] = {23, 24, 25, 29, 30, 31};
  const size_t counts[] = {3, 3};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  linea_edit edits[2] = {nullptr, nullptr};
  linea_diagnostics d = nullptr;
  fail_every_allocation_on_a_fresh_copy(
      base, 24,
      [&](linea_surface s) {
        edits[0] = edits[1] = nullptr;
        d = nullptr;
        return linea_surface_insert_sweep_pattern(s, &p, paths, counts, nullptr, 2, edits, &d);
      },
      [&](linea_surface s) {
        expect_edit_matches_surface(edits[0], s, false);
        expect_edit_matches_surface(edits[1], s);
        size_t features = 0;
        EXPECT_EQ(linea_surface_feature_count(s, &features), LINEA_OK);
        EXPECT_EQ(features, 3u);  // the move and the two ribs
        linea_edit_release(edits[0]);
        linea_edit_release(edits[1]);
        linea_diagnostics_release(d);
      });
  linea_surface_release(base);
}

TEST(OutOfMemory, InsertSweepGeneratedPatternEveryAllocationOnAFreshCopy) {
  linea_surface base = create(grid(10, 4, [](int i, int j) { return 0.05 * i * j; }));
  const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
  const int32_t path[] = {23, 24, 25};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path;
  p.directrix_count = 3;
  linea_pattern_transform t;
  linea_pattern_transform_init(&t);
  t.step[0] = 6.0;  // the grid's vertices are one unit apart: columns 1-3, then 7-9
  linea_edit edits[2] = {nullptr, nullptr};
  fail_every_allocation_on_a_fresh_copy(
      base, 24,
      [&](linea_surface s) {
        edits[0] = edits[1] = nullptr;
        return linea_surface_insert_sweep_generated_pattern(s, &p, 2, &t, edits, nullptr);
      },
      [&](linea_surface s) {
        expect_edit_matches_surface(edits[0], s, false);
        expect_edit_matches_surface(edits[1], s);
        linea_edit_release(edits[0]);
        linea_edit_release(edits[1]);
      });
  linea_surface_release(base);
}

// A pattern's members go in as one edit of the control mesh: all or none.
// The two ribs stand on row 2, columns 1-3 and 7-9, clear of each other's faces.
TEST(OutOfMemory, InsertSweepPattern) {
  linea_surface s = create(grid(10, 4, [](int i, int j) { return 0.05 * i * j; }));
  const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
  const int32_t paths[] = {23, 24, 25, 29, 30, 31};
  const size_t counts[] = {3, 3};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  linea_edit edits[2] = {nullptr, nullptr};
  const int reached = fail_every_allocation(
      [&] { return linea_surface_insert_sweep_pattern(s, &p, paths, counts, nullptr, 2, edits, nullptr); },
      [&] {
        return surface_and_history_hash(s) ^ reinterpret_cast<uintptr_t>(edits[0]) ^
               reinterpret_cast<uintptr_t>(edits[1]);
      },
      true);  // the insertions evaluate limit normals (OpenSubdiv)
  EXPECT_GT(reached, 10);
  linea_edit_release(edits[0]);
  linea_edit_release(edits[1]);
  linea_surface_release(s);
}

// It first found that a failed call's message allocated in the firewall
// (std::terminate under memory exhaustion; see AFailedCallsMessageNeedsNoMemory).
TEST(OutOfMemory, ApplyCharacterLine) {
  std::vector<double> points;
  // 12 x 12 control points: enough of them stay outside the limiting circle to
  // be fixed (on an 8 x 8 net every one reaches into it and the net has no fixed node).
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) points.insert(points.end(), {10.0 * i / 11, 10.0 * j / 11, 0.0});
  linea_bspline b = nullptr;
  ASSERT_EQ(linea_bspline_create(3, 3, 12, 12, nullptr, 0, nullptr, 0, points.data(), nullptr, &b), LINEA_OK);
  std::vector<double> limiting;
  // k % 32: the last point repeats the first exactly (sin(2 pi) is not 0 in doubles).
  for (int k = 0; k <= 32; ++k)
    limiting.insert(limiting.end(),
                    {5 + 3.5 * std::cos((k % 32) * M_PI / 16), 5 + 3.5 * std::sin((k % 32) * M_PI / 16), 0.0});
  const double target[] = {4.0, 5.0, 0.3, 6.0, 5.0, 0.3};
  linea_charline_params params;
  linea_charline_params_init(&params);
  params.target = target;
  params.target_count = 2;
  params.limiting = limiting.data();
  params.limiting_count = limiting.size() / 3;
  params.target_points = 4;
  params.limiting_points = 12;  // fewer allocations: the loop runs the call once per allocation
  params.adaptive_epsilon = 0;
  EXPECT_GT(fail_every_allocation([&] { return linea_bspline_apply_character_line(b, &params, nullptr); },
                                  [&] { return bspline_hash(b); }),
            10);
  linea_bspline_release(b);
}

}  // namespace
