// Writes the model-file seed corpus: small models saved by Linea itself (surface and B-spline histories).
#include <linea/linea.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/test_meshes.h"

namespace {

linea_surface grid_surface() {
  const linea::test::TestMesh m = linea::test::grid(6, 4, [](int i, int j) { return 0.05 * i * j; });
  linea_surface s = nullptr;
  linea_surface_create(nullptr, m.positions.data(), m.vertex_count(), m.face_sizes.data(), m.face_sizes.size(),
                       m.face_vertices.data(), m.face_vertices.size(), &s);
  return s;
}

bool rib(linea_surface s, const int32_t* path, size_t count, linea_feature_class feature_class) {
  static const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.feature_class = feature_class;
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path;
  p.directrix_count = count;
  p.behaviour = LINEA_BEHAVIOUR_MONOTONE;
  p.k0 = 0.5;
  p.k1 = 1.2;
  return linea_surface_insert_sweep(s, &p, nullptr, nullptr) == LINEA_OK;
}

// A closed polygon of `count` vertices on the circle about (cx, cy) on z = 0,
// its first vertex repeated at the end, as flat xyz.
std::vector<double> closed_circle(double cx, double cy, double radius, int count) {
  std::vector<double> points;
  for (int k = 0; k <= count; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * (k % count) / count;
    points.insert(points.end(), {cx + radius * std::cos(a), cy + radius * std::sin(a), 0.0});
  }
  return points;
}

// A character line from the two-point `target` within `limiting`, with few points (a seed stays small).
linea_charline_params small_line(const double* target, const std::vector<double>& limiting) {
  linea_charline_params p;
  linea_charline_params_init(&p);
  p.target = target;
  p.target_count = 2;
  p.limiting = limiting.data();
  p.limiting_count = limiting.size() / 3;
  p.target_points = 4;
  p.limiting_points = 12;
  return p;
}

// A flat 10 x 10 cubic plate over [0, 1]^2 (control points at the Greville
// abscissae of its clamped uniform knots) with a short lifted character line
// and a moved control point (`lines` false: the plate alone, nothing recorded).
bool bspline_model(const std::string& path, bool lines) {
  constexpr int n = 10;
  auto knot = [](int k) { return std::min(1.0, std::max(0.0, (k - 3) / double(n - 3))); };
  std::vector<double> points;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      points.insert(points.end(), {(knot(i + 1) + knot(i + 2) + knot(i + 3)) / 3.0,
                                   (knot(j + 1) + knot(j + 2) + knot(j + 3)) / 3.0, 0.0});
  linea_bspline b = nullptr;
  if (linea_bspline_create(3, 3, n, n, nullptr, 0, nullptr, 0, points.data(), nullptr, &b) != LINEA_OK) return false;
  bool ok = true;
  if (lines) {
    const double target[] = {0.4, 0.5, 0.05, 0.6, 0.5, 0.05};
    const std::vector<double> limiting = closed_circle(0.5, 0.5, 0.3, 16);
    linea_charline_params p = small_line(target, limiting);
    p.adaptive_epsilon = 0.0;
    p.knots_auto = 0;
    const double lifted[] = {0.0, 0.0, 0.1};
    ok = linea_bspline_apply_character_line(b, &p, nullptr) == LINEA_OK &&
         linea_bspline_move_control_point(b, 0, 0, lifted) == LINEA_OK;
  }
  ok = ok && linea_bspline_save_model(b, path.c_str()) == LINEA_OK;
  linea_bspline_release(b);
  return ok;
}

// A flat 8 x 8 grid with a rib and a short lifted character line across it.
bool charline_model(const std::string& path) {
  const linea::test::TestMesh m = linea::test::flat_grid(8, 8);
  linea_surface s = nullptr;
  if (linea_surface_create(nullptr, m.positions.data(), m.vertex_count(), m.face_sizes.data(), m.face_sizes.size(),
                           m.face_vertices.data(), m.face_vertices.size(), &s) != LINEA_OK)
    return false;
  const int32_t row[] = {38, 39, 40, 41};
  const double target[] = {3.2, 3.6, 0.2, 4.8, 4.4, 0.4};
  const std::vector<double> limiting = closed_circle(4.0, 4.0, 2.5, 24);
  linea_charline_params p = small_line(target, limiting);
  p.max_steps = 0;
  const bool ok = rib(s, row, 4, LINEA_FEATURE_RIB) && linea_surface_apply_character_line(s, &p, nullptr) == LINEA_OK &&
                  linea_surface_save_model(s, path.c_str()) == LINEA_OK;
  linea_surface_release(s);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string dir = argv[1];
  const int32_t path[] = {15, 16, 17};
  const int32_t other[] = {8, 9};
  int failures = 0;
  linea_surface plain = grid_surface();
  failures += linea_surface_save_model(plain, (dir + "/plain.json").c_str()) != LINEA_OK;
  linea_surface s = grid_surface();
  failures += !rib(s, path, 3, LINEA_FEATURE_RIB);
  failures += linea_surface_save_model(s, (dir + "/rib.json").c_str()) != LINEA_OK;
  failures += linea_surface_set_edge_sharpness(s, 0, 1, 3.0) != LINEA_OK;
  const double to[] = {0.0, 0.0, 0.4};
  failures += linea_surface_move_vertex(s, 2, to) != LINEA_OK;
  failures += !rib(s, other, 2, LINEA_FEATURE_GROOVE);
  failures += linea_surface_feature_suppress(s, 0, 1) != LINEA_OK;
  failures += linea_surface_save_model(s, (dir + "/history.json").c_str()) != LINEA_OK;
  linea_surface_release(s);
  linea_surface_release(plain);
  failures += !charline_model(dir + "/charline.json");
  failures += !bspline_model(dir + "/bspline_plain.json", false);
  failures += !bspline_model(dir + "/bspline_history.json", true);
  if (failures) std::fprintf(stderr, "make_model_seeds: %d calls failed: %s\n", failures, linea_last_error_message());
  return failures ? 1 : 0;
}
