// The demo's embedded default models, built in code so that `linea demo` needs no input file.
#include "demo_models.h"

#include <array>
#include <cmath>

namespace linea_cli {

namespace {

constexpr double pi = 3.14159265358979323846;

void add_vertex(DemoModel& model, double x, double y, double z) {
  model.positions.insert(model.positions.end(), {x, y, z});
}

void add_quad(DemoModel& model, int32_t a, int32_t b, int32_t c, int32_t d) {
  model.face_sizes.push_back(4);
  model.face_vertices.insert(model.face_vertices.end(), {a, b, c, d});
}

}  // namespace

DemoModel make_vase_model() {
  // (radius, height) from the foot to the lip: a belly, a neck and a flared lip.
  static constexpr std::array<std::array<double, 2>, 10> profile{{{0.55, 0.00},
                                                                  {0.75, 0.15},
                                                                  {0.95, 0.40},
                                                                  {1.00, 0.70},
                                                                  {0.90, 1.00},
                                                                  {0.70, 1.30},
                                                                  {0.50, 1.60},
                                                                  {0.42, 1.85},
                                                                  {0.48, 2.05},
                                                                  {0.60, 2.20}}};
  constexpr int32_t segments = 16;  // even, so the bottom fan closes with quads
  const auto rings = static_cast<int32_t>(profile.size());

  DemoModel model;
  model.name = "vase";
  model.description = "vase of revolution, 10 profile points x 16 segments, open top";
  for (const auto& [radius, height] : profile) {
    for (int32_t j = 0; j < segments; ++j) {
      const double angle = 2.0 * pi * j / segments;
      add_vertex(model, radius * std::cos(angle), radius * std::sin(angle), height);
    }
  }
  auto ring_vertex = [&](int32_t ring, int32_t j) { return ring * segments + (j % segments); };

  // Side quads are ordered counter-clockwise seen from outside (normals point outwards).
  for (int32_t i = 0; i + 1 < rings; ++i)
    for (int32_t j = 0; j < segments; ++j)
      add_quad(model, ring_vertex(i, j), ring_vertex(i, j + 1), ring_vertex(i + 1, j + 1),
               ring_vertex(i + 1, j));

  // The foot: a pole slightly above the lowest ring, so the base reads as a shallow
  // dome, joined to every other ring vertex by quads (no triangles, no n-gon).
  const auto pole = static_cast<int32_t>(model.positions.size() / 3);
  add_vertex(model, 0.0, 0.0, 0.05);
  for (int32_t j = 0; j < segments; j += 2)
    add_quad(model, pole, ring_vertex(0, j + 2), ring_vertex(0, j + 1), ring_vertex(0, j));
  return model;
}

DemoModel make_door_panel_model() {
  constexpr int32_t columns = 8, rows = 6;  // quads
  constexpr double width = 1.2, height = 0.9;
  constexpr int32_t crease_row = 4;         // the character line, above the middle
  constexpr double crease_sharpness = 2.5;  // semi-sharp: a crisp but rounded line

  DemoModel model;
  model.name = "door_panel";
  model.description = "car-door-like panel, 8 x 6 quads, semi-sharp character line";
  for (int32_t r = 0; r <= rows; ++r) {
    for (int32_t c = 0; c <= columns; ++c) {
      const double x = width * c / columns;
      const double y = height * r / rows;
      const double s = (x - 0.5 * width) / (0.5 * width);    // -1..1 across
      const double t = (y - 0.5 * height) / (0.5 * height);  // -1..1 up
      // Gently convex in both directions, like sheet metal; the character line's
      // row stands a little proud so that the crease has something to sharpen.
      double z = 0.12 * (1.0 - s * s) + 0.05 * (1.0 - t * t);
      if (r == crease_row) z += 0.025;
      add_vertex(model, x, y, z);
    }
  }
  auto grid_vertex = [&](int32_t r, int32_t c) { return r * (columns + 1) + c; };
  for (int32_t r = 0; r < rows; ++r)
    for (int32_t c = 0; c < columns; ++c)
      add_quad(model, grid_vertex(r, c), grid_vertex(r, c + 1), grid_vertex(r + 1, c + 1),
               grid_vertex(r + 1, c));
  for (int32_t c = 0; c < columns; ++c)
    model.creases.push_back(
        {grid_vertex(crease_row, c), grid_vertex(crease_row, c + 1), crease_sharpness});
  return model;
}

std::vector<DemoModel> demo_models() {
  return {make_vase_model(), make_door_panel_model()};
}

}  // namespace linea_cli
