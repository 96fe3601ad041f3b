// What the feature-model C API tests share: a grid with ribs, a rib's parameters, a control-mesh fingerprint.
#pragma once

#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace linea::test {

constexpr int model_nx = 12, model_ny = 10;

inline int32_t model_vertex(int i, int j) { return j * (model_nx + 1) + i; }

// A rib along row `row` from column `from` to `to`; the arrays live in the struct.
struct RibSpec {
  double section[12] = {-0.2, 0, 0, -0.1, 0, 0.3, 0.1, 0, 0.3, 0.2, 0, 0};
  std::vector<int32_t> path;
  linea_sweep_params params;
  RibSpec(int row, int from, int to, double k = 1.0) {
    for (int i = from; i <= to; ++i) path.push_back(model_vertex(i, row));
    linea_sweep_params_init(&params);
    params.section_points = section;
    params.section_point_count = 4;
    params.directrix = path.data();
    params.directrix_count = path.size();
    params.k = k;
  }
  RibSpec(const RibSpec&) = delete;
};

// A bumpy grid with three ribs inserted through linea_surface_insert_sweep.
inline linea_surface modelled_surface() {
  linea_surface s = create(grid(model_nx, model_ny, bumpy_height));
  for (int row : {2, 5, 8}) {
    RibSpec rib(row, 2, 8);
    EXPECT_EQ(linea_surface_insert_sweep(s, &rib.params, nullptr, nullptr), LINEA_OK) << linea_last_error_message();
  }
  return s;
}

// The control mesh as exact bytes, with the history's sizes.
struct Fingerprint {
  std::vector<double> positions;
  std::vector<int32_t> sizes, loops;
  std::size_t features = 0, undo = 0, redo = 0;
  bool operator==(const Fingerprint& o) const {
    return positions.size() == o.positions.size() &&
           std::memcmp(positions.data(), o.positions.data(), positions.size() * sizeof(double)) == 0 &&
           sizes == o.sizes && loops == o.loops && features == o.features && undo == o.undo && redo == o.redo;
  }
};

inline Fingerprint fingerprint(linea_surface s) {
  Fingerprint f;
  std::size_t v = 0, n = 0, fv = 0;
  EXPECT_EQ(linea_surface_level_counts(s, 0, &v, &n, &fv), LINEA_OK);
  f.positions.resize(3 * v);
  f.sizes.resize(n);
  f.loops.resize(fv);
  EXPECT_EQ(linea_surface_level_positions(s, 0, f.positions.data(), v), LINEA_OK);
  EXPECT_EQ(linea_surface_level_faces(s, 0, f.sizes.data(), n, f.loops.data(), fv), LINEA_OK);
  EXPECT_EQ(linea_surface_feature_count(s, &f.features), LINEA_OK);
  EXPECT_EQ(linea_surface_undo_count(s, &f.undo, &f.redo), LINEA_OK);
  return f;
}

}  // namespace linea::test
