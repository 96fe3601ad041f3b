// The subdivision surface's feature model when memory runs out: every call fails cleanly at every
// allocation and changes nothing.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "capi/handle_hash.h"
#include "support/capi_surfaces.h"
#include "support/allocation_failures.h"

namespace linea::test {
namespace {

// The control mesh bit for bit, and the history's size, states and undo depths.
std::vector<uint64_t> state_of(linea_surface s) {
  std::vector<uint64_t> out{surface_hash(s)};
  size_t count = 0, undo = 0, redo = 0;
  linea_surface_feature_count(s, &count);
  linea_surface_undo_count(s, &undo, &redo);
  out.insert(out.end(), {count, undo, redo});
  for (size_t k = 0; k < count; ++k) {
    linea_feature_info info;
    std::memset(&info, 0, sizeof(info));
    info.struct_size = sizeof(info);
    linea_surface_feature_info(s, k, &info);
    out.insert(out.end(), {static_cast<uint64_t>(info.id), static_cast<uint64_t>(info.kind),
                           static_cast<uint64_t>(info.state)});
  }
  return out;
}

// Regeneration refines: OpenSubdiv's leaks on bad_alloc are not Linea's.
long fail_every_allocation(linea_surface s, const std::function<linea_status()>& call) {
  return linea::test::fail_every_allocation(call, [&] { return state_of(s); }, /*osd_leaks=*/true);
}

// Two ribs on a bumpy 8 x 6 grid, a crease and a moved vertex: four entries.
struct ModelOutOfMemory : ::testing::Test {
  linea_surface s = create(grid(8, 6, [](int i, int j) { return 0.04 * i * j; }));
  ModelOutOfMemory() {
    const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
    const int32_t first[] = {19, 20, 21}, second[] = {40, 41, 42};
    linea_sweep_params p;
    linea_sweep_params_init(&p);
    p.section_points = section;
    p.section_point_count = 3;
    p.directrix = first;
    p.directrix_count = 3;
    EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_OK)
        << linea_last_error_message();
    p.directrix = second;
    EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_OK)
        << linea_last_error_message();
    EXPECT_EQ(linea_surface_set_edge_sharpness(s, 0, 1, 2.0), LINEA_OK)
        << linea_last_error_message();
    const double moved[3] = {8.0, 0.0, 0.5};
    EXPECT_EQ(linea_surface_move_vertex(s, 8, moved), LINEA_OK) << linea_last_error_message();
    size_t count = 0;
    linea_surface_feature_count(s, &count);
    EXPECT_EQ(count, 4u);
  }
  ~ModelOutOfMemory() override { linea_surface_release(s); }
};

TEST_F(ModelOutOfMemory, SuppressAndUnsuppress) {
  EXPECT_GT(fail_every_allocation(s, [&] { return linea_surface_feature_suppress(s, 0, 1); }), 0);
  EXPECT_GT(fail_every_allocation(s, [&] { return linea_surface_feature_suppress(s, 0, 0); }), 0);
}

TEST_F(ModelOutOfMemory, DeleteAndMove) {
  EXPECT_GT(fail_every_allocation(s, [&] { return linea_surface_feature_move(s, 1, 0); }), 0);
  EXPECT_GT(fail_every_allocation(s, [&] { return linea_surface_feature_delete(s, 0); }), 0);
}

TEST_F(ModelOutOfMemory, MoveVertexAndSetCrease) {
  const double p[3] = {4.0, 3.0, 0.9};
  EXPECT_GT(fail_every_allocation(s, [&] { return linea_surface_move_vertex(s, 31, p); }), 0);
  EXPECT_GT(
      fail_every_allocation(s, [&] { return linea_surface_set_edge_sharpness(s, 1, 2, 1.5); }), 0);
}

TEST_F(ModelOutOfMemory, UndoAndRedo) {
  EXPECT_GT(fail_every_allocation(s, [&] { return linea_surface_undo(s); }), 0);
  EXPECT_GT(fail_every_allocation(s, [&] { return linea_surface_undo(s); }), 0);
  EXPECT_GT(fail_every_allocation(s, [&] { return linea_surface_redo(s); }), 0);
}

}  // namespace
}  // namespace linea::test
