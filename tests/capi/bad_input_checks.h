// What the bad-input tests share: a live surface of each kind, handles that are not it, and checks.
#pragma once

#include <linea/linea.h>

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "capi/handle_hash.h"
#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace linea::test {

// Expects `expected` and a message that contains `needle` (the parameter at fault).
inline void expect_refused(linea_status got, linea_status expected, const std::string& needle) {
  EXPECT_EQ(got, expected) << linea_status_name(got) << ": " << linea_last_error_message();
  const std::string message = linea_last_error_message();
  EXPECT_FALSE(message.empty());
  EXPECT_NE(message.find(needle), std::string::npos) << "message: " << message;
}

// One live handle of every kind, and pointers that are no live handle at all.
struct Handles {
  linea_surface surface = nullptr;    // a refined, creased grid
  linea_bspline bspline = nullptr;    // a bicubic patch
  linea_diagnostics diagnostics = nullptr;
  linea_edit edit = nullptr;
  linea_surface released_surface = nullptr;
  linea_bspline released_bspline = nullptr;
  double junk[32] = {};               // never a handle

  Handles() {
    const TestMesh m = grid(6, 4, [](int i, int j) { return 0.05 * i * j; });
    surface = create(m);
    EXPECT_EQ(linea_surface_set_edge_sharpness(surface, 8, 9, 2.0), LINEA_OK);
    EXPECT_EQ(linea_surface_refine(surface, 1), LINEA_OK);
    std::vector<double> points;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) points.insert(points.end(), {double(i), double(j), 0.1 * i});
    EXPECT_EQ(linea_bspline_create(3, 3, 5, 5, nullptr, 0, nullptr, 0, points.data(), nullptr,
                                   &bspline),
              LINEA_OK);
    // A rib on a clone gives a real edit; a refused check gives a real diagnostics list.
    linea_surface other = create(m);
    const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
    const int32_t path[] = {15, 16, 17};
    linea_sweep_params p;
    linea_sweep_params_init(&p);
    p.section_points = section;
    p.section_point_count = 3;
    p.directrix = path;
    p.directrix_count = 3;
    EXPECT_EQ(linea_surface_insert_sweep(other, &p, &edit, nullptr), LINEA_OK)
        << linea_last_error_message();
    p.k = -1.0;
    EXPECT_EQ(linea_surface_check_sweep(other, &p, &diagnostics), LINEA_OK);
    released_surface = other;
    linea_surface_release(other);
    linea_bspline copy = nullptr;
    EXPECT_EQ(linea_bspline_clone(bspline, &copy), LINEA_OK);
    released_bspline = copy;
    linea_bspline_release(copy);
  }
  ~Handles() {
    linea_surface_release(surface);
    linea_bspline_release(bspline);
    linea_diagnostics_release(diagnostics);
    linea_edit_release(edit);
  }
  Handles(const Handles&) = delete;
  Handles& operator=(const Handles&) = delete;

  // Everything that must be refused where a linea_surface is expected.
  std::vector<linea_surface> not_surfaces() {
    return {nullptr, released_surface, reinterpret_cast<linea_surface>(bspline),
            reinterpret_cast<linea_surface>(diagnostics), reinterpret_cast<linea_surface>(edit),
            reinterpret_cast<linea_surface>(junk)};
  }
  std::vector<linea_bspline> not_bsplines() {
    return {nullptr, released_bspline, reinterpret_cast<linea_bspline>(surface),
            reinterpret_cast<linea_bspline>(edit), reinterpret_cast<linea_bspline>(junk)};
  }
  std::vector<linea_edit> not_edits() {
    return {nullptr, reinterpret_cast<linea_edit>(released_surface),
            reinterpret_cast<linea_edit>(surface), reinterpret_cast<linea_edit>(diagnostics),
            reinterpret_cast<linea_edit>(junk)};
  }
  std::vector<linea_diagnostics> not_diagnostics() {
    return {nullptr, reinterpret_cast<linea_diagnostics>(released_surface),
            reinterpret_cast<linea_diagnostics>(surface), reinterpret_cast<linea_diagnostics>(edit),
            reinterpret_cast<linea_diagnostics>(junk)};
  }

  uint64_t hash() const { return surface_hash(surface) ^ (bspline_hash(bspline) * 31); }
};

// Runs `call` with every non-handle; each must be refused with INVALID_HANDLE
// naming `parameter`, and no live handle may change.
template <typename Handle, typename Call>
void expect_handles_refused(Handles& h, const std::vector<Handle>& bad, const char* parameter,
                            Call call) {
  const uint64_t before = h.hash();
  for (Handle handle : bad) {
    SCOPED_TRACE(handle == nullptr ? "NULL handle" : "dead or foreign handle");
    expect_refused(call(handle), LINEA_ERROR_INVALID_HANDLE, parameter);
  }
  EXPECT_EQ(h.hash(), before);
}

}  // namespace linea::test
