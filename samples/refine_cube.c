/* Sample: build a cube from arrays, crease one edge, refine to level 2, print limit points. */
#include <linea/linea.h>

#include <stdio.h>
#include <stdlib.h>

/* Prints the failed call, its status and Linea's message, and returns 1. */
static int report(const char* call, linea_status status) {
  fprintf(stderr, "refine_cube: %s failed: %s: %s\n", call, linea_status_name(status),
          linea_last_error_message());
  return 1;
}

#define TRY(call)                                       \
  do {                                                  \
    linea_status try_status_ = (call);                  \
    if (try_status_ != LINEA_OK) {                      \
      exit_code = report(#call, try_status_);           \
      goto done;                                        \
    }                                                   \
  } while (0)

int main(void) {
  /* The unit cube: 8 corners, 6 quads oriented outwards. */
  static const double positions[8 * 3] = {
      0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, /* bottom z = 0 */
      0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, /* top z = 1 */
  };
  static const int32_t face_sizes[6] = {4, 4, 4, 4, 4, 4};
  static const int32_t face_vertices[6 * 4] = {
      0, 3, 2, 1, /* bottom */
      4, 5, 6, 7, /* top */
      0, 1, 5, 4, /* front */
      1, 2, 6, 5, /* right */
      2, 3, 7, 6, /* back */
      3, 0, 4, 7, /* left */
  };
  const int32_t level = 2;
  int exit_code = 0;
  linea_surface surface = NULL;
  double* points = NULL;
  linea_surface_options options;
  linea_surface_info info;
  size_t vertex_count = 0, face_count = 0, face_vertex_count = 0, i;
  double sharpness = 0.0;
  double centre[3];

  printf("Linea %s (header %d.%d.%d)\n", linea_version(), LINEA_VERSION_MAJOR,
         LINEA_VERSION_MINOR, LINEA_VERSION_PATCH);
  if (linea_version_number() / 10000 != LINEA_VERSION_MAJOR) {
    fprintf(stderr, "refine_cube: library ABI %d does not match header ABI %d\n",
            (int)(linea_version_number() / 10000), LINEA_VERSION_MAJOR);
    return 1;
  }

  TRY(linea_surface_options_init(&options));
  TRY(linea_surface_create(&options, positions, 8, face_sizes, 6, face_vertices, 24, &surface));

  /* A fully sharp crease along the top front edge, a semi-sharp one beside it. */
  TRY(linea_surface_set_edge_sharpness(surface, 4, 5, 10.0));
  TRY(linea_surface_set_edge_sharpness(surface, 5, 6, 2.5));
  TRY(linea_surface_get_edge_sharpness(surface, 5, 6, &sharpness));
  printf("edge (5,6) sharpness %.2f\n", sharpness);

  info.struct_size = sizeof(info);
  TRY(linea_surface_get_info(surface, &info));
  printf("control mesh: %zu vertices, %zu faces, %zu edges, Euler characteristic %d, genus %d, "
         "%zu creased edges\n",
         info.vertex_count, info.face_count, info.edge_count, (int)info.euler_characteristic,
         (int)info.genus, info.crease_edge_count);

  TRY(linea_surface_refine(surface, level));
  TRY(linea_surface_level_counts(surface, level, &vertex_count, &face_count, &face_vertex_count));
  printf("level %d: %zu vertices, %zu faces, %zu face-vertices\n", (int)level, vertex_count,
         face_count, face_vertex_count);

  points = (double*)malloc(3 * vertex_count * sizeof(double));
  if (points == NULL) {
    fprintf(stderr, "refine_cube: out of memory\n");
    exit_code = 1;
    goto done;
  }
  TRY(linea_surface_limit_points(surface, level, points, NULL, vertex_count));
  printf("first limit points of level %d:\n", (int)level);
  for (i = 0; i < 4 && i < vertex_count; ++i)
    printf("  %zu: (%.6f, %.6f, %.6f)\n", i, points[3 * i], points[3 * i + 1],
           points[3 * i + 2]);

  TRY(linea_surface_limit_evaluate(surface, 1, 0.5, 0.5, centre, NULL, NULL, NULL));
  printf("limit point at the centre of the top face: (%.6f, %.6f, %.6f)\n", centre[0], centre[1],
         centre[2]);

done:
  free(points);
  linea_surface_release(surface);
  return exit_code;
}
