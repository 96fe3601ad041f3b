// Writes the model-file seed corpus: small models saved by Linea itself (a rib, a crease, a moved vertex, a pattern).
#include <linea/linea.h>

#include <cstdio>
#include <string>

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
  if (failures) std::fprintf(stderr, "make_model_seeds: %d calls failed: %s\n", failures, linea_last_error_message());
  return failures ? 1 : 0;
}
