// The demo's embedded default models, built in code so that `linea demo` needs no input file.
#include "demo_models.h"

#include <array>
#include <cmath>
#include <utility>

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

// A feature with the library's defaults but for its class and section. Sections are
// drawn in the xz plane, x across the directrix, bulging towards +z: only their
// shape matters, the library places a copy at every directrix vertex.
DemoFeature make_feature(std::string name, linea_feature_class feature_class,
                         std::vector<double> section) {
  DemoFeature feature;
  feature.name = std::move(name);
  feature.spec.scalars.feature_class = feature_class;
  feature.spec.section_points = std::move(section);
  return feature;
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

  // A rib around the belly: the closed ring 3 (radius 1, all interior vertices). The
  // section, 0.16 wide, fits between rings 2 and 4 (about 0.3 away); its boundary is
  // creased for a crisp line.
  DemoFeature rib = make_feature("rib", LINEA_FEATURE_RIB,
                                 {-0.08, 0, 0, -0.045, 0, 0.06, 0.045, 0, 0.06, 0.08, 0, 0});
  rib.spec.scalars.directrix_closed = 1;
  rib.spec.scalars.crease_sharpness = 2.0;
  std::vector<int32_t>& ring = rib.selections.emplace_back();
  for (int32_t j = 0; j < segments; ++j) ring.push_back(ring_vertex(3, j));
  model.features.push_back(std::move(rib));

  // A pattern of four cavities: the same parameters on four vertical paths (rings 4 to
  // 8, every quarter turn; ring 9 is the boundary). A cavity vanishes at both ends of
  // its path and keeps the end vertices, so only rings 5 to 7 are cut, whose 1-rings
  // stay clear of the rib's. The narrowest of them has 0.165 between neighbours, so
  // the section is 0.12 wide.
  DemoFeature cavities = make_feature("cavities", LINEA_FEATURE_CAVITY,
                                      {-0.06, 0, 0, -0.03, 0, 0.035, 0.03, 0, 0.035, 0.06, 0, 0});
  for (int32_t j = 0; j < segments; j += segments / 4)
    cavities.selections.push_back({ring_vertex(4, j), ring_vertex(5, j), ring_vertex(6, j),
                                   ring_vertex(7, j), ring_vertex(8, j)});
  model.features.push_back(std::move(cavities));

  // A boss between the first two cavities: the outline is the loop of edges around
  // rings 5 to 7 and segments 1 to 3 (the edges along segments 1 and 3 border the
  // cavities' 1-rings, which the boss leaves alone), given by the vertices' positions
  // as a stylist would draw it on the surface. It rises along the outward normal of
  // the vase's wall at the loop's centre and tapers to 70 % of its size at the top.
  DemoFeature boss = make_feature("boss", LINEA_FEATURE_BOSS, {});
  boss.spec.scalars.section_closed = 1;
  boss.spec.scalars.behaviour = LINEA_BEHAVIOUR_MONOTONE;
  boss.spec.scalars.k0 = 1.0;
  boss.spec.scalars.k1 = 0.7;
  boss.spec.scalars.scale_height = 0;  // the taper narrows the top, the height stays
  boss.spec.scalars.crease_sharpness = 2.0;
  constexpr std::array<std::array<int32_t, 2>, 8> outline{
      {{5, 1}, {5, 2}, {5, 3}, {6, 3}, {7, 3}, {7, 2}, {7, 1}, {6, 1}}};  // (ring, segment)
  for (const auto& [r, j] : outline) {
    const auto* p = &model.positions[3 * static_cast<std::size_t>(ring_vertex(r, j))];
    boss.spec.section_points.insert(boss.spec.section_points.end(), p, p + 3);
  }
  // The wall's outward normal at ring 6 in the (radius, height) plane of segment 2.
  const double slope_r = profile[7][0] - profile[5][0], slope_z = profile[7][1] - profile[5][1];
  const double length = std::hypot(slope_r, slope_z);
  const double normal_r = slope_z / length, normal_z = -slope_r / length;
  const double angle = 2.0 * pi * 2 / segments, boss_height = 0.05;
  const double* centre = &model.positions[3 * static_cast<std::size_t>(ring_vertex(6, 2))];
  boss.spec.directrix_curve = {centre[0], centre[1], centre[2],
                               centre[0] + boss_height * normal_r * std::cos(angle),
                               centre[1] + boss_height * normal_r * std::sin(angle),
                               centre[2] + boss_height * normal_z};
  model.features.push_back(std::move(boss));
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

  // The handle recess: a groove along row 2, below the character line, from column 2
  // to 6. Mixed scale: two monotone portions meeting at the maximum in the middle
  // (position 2 of 5), so the recess is deepest and widest under the hand.
  DemoFeature groove = make_feature("groove", LINEA_FEATURE_GROOVE,
                                    {-0.06, 0, 0, -0.035, 0, 0.045, 0.035, 0, 0.045, 0.06, 0, 0});
  groove.spec.scalars.behaviour = LINEA_BEHAVIOUR_MIXED;
  groove.spec.portions = {{0, LINEA_PORTION_MONOTONE, 0.3, 1.0},
                          {2, LINEA_PORTION_MONOTONE, 1.0, 0.3}};
  std::vector<int32_t>& path = groove.selections.emplace_back();
  for (int32_t c = 2; c <= 6; ++c) path.push_back(grid_vertex(2, c));
  model.features.push_back(std::move(groove));
  return model;
}

DemoPatch make_door_skin_patch() {
  constexpr double width = 1.2, height = 0.9, radius = 1.5;
  DemoPatch patch;
  patch.name = "door_skin";
  patch.description = "door skin, cubic B-spline patch 12 x 10, bent to radius 1.5, character line";
  patch.count_u = 12;
  patch.count_v = 10;
  // Control points at the Greville abscissae of the clamped uniform knots, so the flat
  // patch is exactly [0, W] x [0, H]; then (x, v, 0) goes to (x, R sin(v/R), R cos(v/R)).
  auto greville = [&](int32_t k, int32_t count) {
    const int32_t spans = count - patch.degree;
    double sum = 0.0;
    for (int32_t a = 1; a <= patch.degree; ++a) {
      const int32_t i = k + a - patch.degree;
      sum += i <= 0 ? 0.0 : i >= spans ? 1.0 : static_cast<double>(i) / spans;
    }
    return sum / patch.degree;
  };
  // A point of the bent sheet at flat coordinates (x, v), lifted by `lift` along its normal.
  auto on_cylinder = [&](double x, double v, double lift, std::vector<double>& out) {
    const double r = radius + lift;
    out.insert(out.end(), {x, r * std::sin(v / radius), r * std::cos(v / radius)});
  };
  for (int32_t i = 0; i < patch.count_u; ++i)
    for (int32_t j = 0; j < patch.count_v; ++j)
      on_cylinder(width * greville(i, patch.count_u), height * greville(j, patch.count_v), 0.0,
                  patch.control_points);
  // The character line: straight across at 55 % of the height, from 25 % to 75 % of
  // the width, standing 0.015 proud of the skin (the swage line of a door).
  constexpr int32_t target_samples = 5;
  for (int32_t k = 0; k < target_samples; ++k)
    on_cylinder(width * (0.25 + 0.5 * k / (target_samples - 1)), 0.55 * height, 0.015,
                patch.target);
  // The limiting line: an ellipse on the skin around it, clear of the patch's edges.
  constexpr int32_t limiting_samples = 32;
  for (int32_t k = 0; k <= limiting_samples; ++k) {
    const double t = 2.0 * pi * (k % limiting_samples) / limiting_samples;
    on_cylinder(0.5 * width + 0.45 * width * std::cos(t), 0.55 * height + 0.4 * height * std::sin(t),
                0.0, patch.limiting);
  }
  // The 12 x 10 net has enough free control points inside the ellipse for the eight
  // target points: the line is met in one solve, with no knot inserted.
  patch.knots_auto = false;
  return patch;
}

std::vector<DemoModel> demo_models() {
  return {make_vase_model(), make_door_panel_model()};
}

std::vector<DemoPatch> demo_patches() {
  return {make_door_skin_patch()};
}

}  // namespace linea_cli
