/* Sample 03: a groove with mixed behaviour: portions that deepen it towards the middle. */
#include <linea/linea.h>

#include <stdio.h>
#include <stdlib.h>

#define TRY(call)                                                                   \
  do {                                                                              \
    linea_status try_status_ = (call);                                              \
    if (try_status_ != LINEA_OK) {                                                  \
      fprintf(stderr, "%s failed: %s: %s\n", #call, linea_status_name(try_status_), \
              linea_last_error_message());                                          \
      exit_code = 1;                                                                \
      goto done;                                                                    \
    }                                                                               \
  } while (0)

enum { NX = 10, NY = 6, ROW = NX + 1, VERTICES = ROW * (NY + 1), FACES = NX * NY };

int main(void) {
  static const double tent[4 * 3] = {-0.3, 0, 0, -0.15, 0, 0.4, 0.15, 0, 0.4, 0.3, 0, 0};
  static const int32_t directrix[7] = {3 * ROW + 2, 3 * ROW + 3, 3 * ROW + 4, 3 * ROW + 5,
                                       3 * ROW + 6, 3 * ROW + 7, 3 * ROW + 8};
  /* A handle recess: the scale grows from 0.3 to 1 over directrix positions 0..3, then
   * falls back to 0.3 at position 6 (positions count along the path, not mesh indices). */
  static const linea_portion portions[2] = {{0, LINEA_PORTION_MONOTONE, 0.3, 1.0},
                                            {3, LINEA_PORTION_MONOTONE, 1.0, 0.3}};
  double positions[VERTICES * 3];
  int32_t face_sizes[FACES], face_vertices[FACES * 4];
  int exit_code = 0, c, r;
  size_t added = 0, i;
  linea_surface surface = NULL;
  linea_edit edit = NULL;
  linea_sweep_params params;
  linea_edit_summary summary;
  int32_t* indices = NULL;
  double* points = NULL;

  /* A flat 10 x 6 grid of unit quads in the plane z = 0. */
  for (r = 0; r <= NY; ++r)
    for (c = 0; c <= NX; ++c) {
      positions[3 * (r * ROW + c)] = c;
      positions[3 * (r * ROW + c) + 1] = r;
      positions[3 * (r * ROW + c) + 2] = 0.0;
    }
  for (r = 0; r < NY; ++r)
    for (c = 0; c < NX; ++c) {
      const int f = r * NX + c, a = r * ROW + c;
      face_sizes[f] = 4;
      face_vertices[4 * f] = a;
      face_vertices[4 * f + 1] = a + 1;
      face_vertices[4 * f + 2] = a + ROW + 1;
      face_vertices[4 * f + 3] = a + ROW;
    }
  TRY(linea_surface_create(NULL, positions, VERTICES, face_sizes, FACES, face_vertices,
                           FACES * 4, &surface));

  TRY(linea_sweep_params_init(&params));
  params.feature_class = LINEA_FEATURE_GROOVE; /* into the surface */
  params.section_points = tent;
  params.section_point_count = 4;
  params.directrix = directrix;
  params.directrix_count = 7;
  params.behaviour = LINEA_BEHAVIOUR_MIXED;
  params.portions = portions;
  params.portion_count = 2;
  TRY(linea_surface_insert_sweep(surface, &params, &edit, NULL));

  /* The added vertices carry the groove's shape: its depth under each directrix column. */
  summary.struct_size = sizeof(summary);
  TRY(linea_edit_get_summary(edit, &summary));
  added = summary.added_vertex_count;
  indices = (int32_t*)malloc(added * sizeof(int32_t));
  points = (double*)malloc(3 * added * sizeof(double));
  if (indices == NULL || points == NULL) {
    fprintf(stderr, "out of memory\n");
    exit_code = 1;
    goto done;
  }
  TRY(linea_edit_added_vertices(edit, indices, points, added));
  printf("groove: %zu vertices added\n", added);
  for (c = 2; c <= 8; ++c) {
    double depth = 0.0;
    for (i = 0; i < added; ++i)
      if (points[3 * i] > c - 0.25 && points[3 * i] < c + 0.25 && -points[3 * i + 2] > depth)
        depth = -points[3 * i + 2];
    printf("depth at column %d: %.6f\n", c, depth);
  }

done:
  free(indices);
  free(points);
  linea_edit_release(edit);
  linea_surface_release(surface);
  return exit_code;
}
