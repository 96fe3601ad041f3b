/* The C API driven from a C99 program, as a C host would: versions, options, a 2x2 grid. */
#include <linea/linea.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define CHECK(condition)                                                           \
  do {                                                                             \
    if (!(condition)) {                                                            \
      fprintf(stderr, "%s:%d: CHECK failed: %s (last error: %s)\n", __FILE__,       \
              __LINE__, #condition, linea_last_error_message());                   \
      return 1;                                                                    \
    }                                                                              \
  } while (0)

#define CHECK_OK(call) CHECK((call) == LINEA_OK)

/* A 2x2 grid of unit quads in the z = 0 plane, counter-clockwise seen from +z:
 *   6 7 8
 *   3 4 5
 *   0 1 2 */
static const double grid_positions[9 * 3] = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1,
                                             0, 2, 1, 0, 0, 2, 0, 1, 2, 0, 2, 2, 0};
static const int32_t grid_face_sizes[4] = {4, 4, 4, 4};
static const int32_t grid_face_vertices[16] = {0, 1, 4, 3, 1, 2, 5, 4, 3, 4, 7, 6, 4, 5, 8, 7};

static int test_versions(void) {
  char expected[64];
  sprintf(expected, "%d.%d.%d", LINEA_VERSION_MAJOR, LINEA_VERSION_MINOR, LINEA_VERSION_PATCH);
  CHECK(linea_version() != NULL);
  CHECK(strcmp(linea_version(), expected) == 0);
  CHECK(linea_version_number() == LINEA_VERSION_NUMBER);
  CHECK(strcmp(linea_status_name(LINEA_OK), "LINEA_OK") == 0);
  CHECK(strcmp(linea_status_name(LINEA_ERROR_BUFFER_TOO_SMALL), "LINEA_ERROR_BUFFER_TOO_SMALL") ==
        0);
  return 0;
}

static int test_options(void) {
  linea_surface_options options;
  memset(&options, 0xff, sizeof(options));
  CHECK_OK(linea_surface_options_init(&options));
  CHECK(options.struct_size == sizeof(linea_surface_options));
  CHECK(options.scheme == LINEA_SCHEME_CATMULL_CLARK);
  CHECK(options.boundary == LINEA_BOUNDARY_EDGE_AND_CORNER);
  CHECK(linea_surface_options_init(NULL) == LINEA_ERROR_INVALID_ARGUMENT);
  CHECK(linea_last_error_message()[0] != '\0');
  return 0;
}

static int test_grid(void) {
  linea_surface_options options;
  linea_surface_options read_back;
  linea_surface_info info;
  linea_surface surface = NULL;
  size_t vertices = 0, faces = 0, face_vertices = 0, i;
  double positions[81 * 3];
  int32_t sizes[64];
  int32_t loops[256];
  double p[3], du[3], dv[3], n[3];

  CHECK_OK(linea_surface_options_init(&options));
  CHECK_OK(linea_surface_create(&options, grid_positions, 9, grid_face_sizes, 4,
                                grid_face_vertices, 16, &surface));
  CHECK(surface != NULL);
  CHECK_OK(linea_surface_get_options(surface, &read_back));
  CHECK(read_back.scheme == LINEA_SCHEME_CATMULL_CLARK);

  memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  CHECK_OK(linea_surface_get_info(surface, &info));
  CHECK(info.vertex_count == 9);
  CHECK(info.face_count == 4);
  CHECK(info.edge_count == 12);
  CHECK(info.boundary_edge_count == 8);
  CHECK(info.boundary_loop_count == 1);
  CHECK(info.component_count == 1);
  CHECK(info.euler_characteristic == 1);
  CHECK(info.extraordinary_vertex_count == 0);
  CHECK(info.non_quad_face_count == 0);
  CHECK(info.refined_level == 0);

  CHECK_OK(linea_surface_refine(surface, 2));
  CHECK_OK(linea_surface_level_counts(surface, 0, &vertices, &faces, &face_vertices));
  CHECK(vertices == 9 && faces == 4 && face_vertices == 16);
  CHECK_OK(linea_surface_level_counts(surface, 1, &vertices, &faces, &face_vertices));
  CHECK(vertices == 25 && faces == 16 && face_vertices == 64);
  CHECK_OK(linea_surface_level_counts(surface, 2, &vertices, &faces, &face_vertices));
  CHECK(vertices == 81 && faces == 64 && face_vertices == 256);
  info.struct_size = sizeof(info);
  CHECK_OK(linea_surface_get_info(surface, &info));
  CHECK(info.refined_level == 2);

  CHECK_OK(linea_surface_level_positions(surface, 2, positions, 81));
  for (i = 0; i < 81; ++i) {
    CHECK(fabs(positions[3 * i + 2]) < 1e-12); /* a flat grid stays flat */
    CHECK(positions[3 * i] >= -1e-12 && positions[3 * i] <= 2 + 1e-12);
  }
  CHECK_OK(linea_surface_level_faces(surface, 2, sizes, 64, loops, 256));
  for (i = 0; i < 64; ++i) CHECK(sizes[i] == 4);
  for (i = 0; i < 256; ++i) CHECK(loops[i] >= 0 && loops[i] < 81);

  /* A buffer one vertex short fails, explains itself and writes nothing. */
  for (i = 0; i < 81 * 3; ++i) positions[i] = -7.0;
  CHECK(linea_surface_level_positions(surface, 2, positions, 80) == LINEA_ERROR_BUFFER_TOO_SMALL);
  CHECK(linea_last_error_message() != NULL && linea_last_error_message()[0] != '\0');
  for (i = 0; i < 81 * 3; ++i) CHECK(positions[i] == -7.0);
  CHECK(linea_surface_level_positions(surface, 3, positions, 81) != LINEA_OK);

  /* The limit surface at the centre of face 0 lies in the plane, inside the face, facing +z. */
  CHECK_OK(linea_surface_limit_evaluate(surface, 0, 0.5, 0.5, p, du, dv, n));
  CHECK(fabs(p[2]) < 1e-12);
  CHECK(p[0] > 0.0 && p[0] < 1.0 && p[1] > 0.0 && p[1] < 1.0);
  CHECK(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0) < 1e-9);
  CHECK(n[2] > 0.999);
  CHECK_OK(linea_surface_limit_evaluate(surface, 0, 0.5, 0.5, p, NULL, NULL, NULL));
  CHECK(linea_surface_limit_evaluate(surface, 0, 0.5, 0.5, NULL, NULL, NULL, NULL) ==
        LINEA_ERROR_INVALID_ARGUMENT);
  CHECK(linea_surface_limit_evaluate(surface, 4, 0.5, 0.5, p, NULL, NULL, NULL) != LINEA_OK);

  linea_surface_release(surface);
  return 0;
}

static int test_bad_handles(void) {
  size_t count = 0;
  double p[3];
  linea_surface_info info;
  CHECK(linea_surface_refine(NULL, 1) == LINEA_ERROR_INVALID_HANDLE);
  CHECK(linea_last_error_message()[0] != '\0');
  CHECK(linea_surface_level_counts(NULL, 0, &count, NULL, NULL) == LINEA_ERROR_INVALID_HANDLE);
  CHECK(linea_surface_limit_evaluate(NULL, 0, 0.5, 0.5, p, NULL, NULL, NULL) ==
        LINEA_ERROR_INVALID_HANDLE);
  info.struct_size = sizeof(info);
  CHECK(linea_surface_get_info(NULL, &info) == LINEA_ERROR_INVALID_HANDLE);
  linea_surface_release(NULL); /* a no-op */
  return 0;
}

int main(void) {
  int failures = 0;
  failures += test_versions();
  failures += test_options();
  failures += test_grid();
  failures += test_bad_handles();
  if (failures != 0) {
    fprintf(stderr, "c_api_test: %d test group(s) failed\n", failures);
    return 1;
  }
  printf("c_api_test: all C API checks passed\n");
  return 0;
}
