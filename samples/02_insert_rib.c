/* Sample 02: insert a rib along a path of control-mesh edges of a flat grid. */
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

/* The largest z of the vertices of a level (level 0: the control points, else the limit
 * points of the refined vertices). */
static linea_status highest(linea_surface surface, int32_t level, double* z) {
  size_t count = 0, i;
  double* points;
  linea_status status = linea_surface_level_counts(surface, level, &count, NULL, NULL);
  if (status != LINEA_OK) return status;
  points = (double*)malloc(3 * count * sizeof(double));
  if (points == NULL) return LINEA_ERROR_OUT_OF_MEMORY;
  status = level == 0 ? linea_surface_level_positions(surface, 0, points, count)
                      : linea_surface_limit_points(surface, level, points, NULL, count);
  if (status == LINEA_OK) {
    *z = points[2];
    for (i = 1; i < count; ++i)
      if (points[3 * i + 2] > *z) *z = points[3 * i + 2];
  }
  free(points);
  return status;
}

enum { NX = 10, NY = 6, ROW = NX + 1, VERTICES = ROW * (NY + 1), FACES = NX * NY };

int main(int argc, char** argv) {
  /* A tent 0.6 wide and 0.4 high; only its shape counts, not where it is drawn. */
  static const double tent[4 * 3] = {-0.3, 0, 0, -0.15, 0, 0.4, 0.15, 0, 0.4, 0.3, 0, 0};
  /* Row 3 of the grid, from column 2 to column 8: vertex (c, r) is r * ROW + c. */
  static const int32_t directrix[7] = {3 * ROW + 2, 3 * ROW + 3, 3 * ROW + 4, 3 * ROW + 5,
                                       3 * ROW + 6, 3 * ROW + 7, 3 * ROW + 8};
  const char* output = argc > 1 ? argv[1] : "rib.obj";
  double positions[VERTICES * 3];
  int32_t face_sizes[FACES], face_vertices[FACES * 4];
  int exit_code = 0, c, r;
  linea_surface surface = NULL;
  linea_edit edit = NULL;
  linea_sweep_params params;
  linea_edit_summary summary;
  double control_top = 0.0, limit_top = 0.0;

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

  /* Everything not set keeps its default: constant scale k = 1, no crease. */
  TRY(linea_sweep_params_init(&params));
  params.feature_class = LINEA_FEATURE_RIB;
  params.section_points = tent;
  params.section_point_count = 4;
  params.directrix = directrix;
  params.directrix_count = 7;
  TRY(linea_surface_insert_sweep(surface, &params, &edit, NULL));

  summary.struct_size = sizeof(summary);
  TRY(linea_edit_get_summary(edit, &summary));
  printf("rib: vertices %zu -> %zu, faces %zu -> %zu\n", summary.vertices_before,
         summary.vertices_after, summary.faces_before, summary.faces_after);
  printf("removed %zu vertices and %zu faces, added %zu vertices and %zu faces\n",
         summary.removed_vertex_count, summary.removed_face_count, summary.added_vertex_count,
         summary.added_face_count);

  /* The rib's top: the highest control vertex, and the highest point of the limit surface. */
  TRY(highest(surface, 0, &control_top));
  TRY(linea_surface_refine(surface, 3));
  TRY(highest(surface, 3, &limit_top));
  printf("control mesh height %.6f\n", control_top);
  printf("limit surface height %.6f\n", limit_top);

  TRY(linea_surface_write_file(surface, output, 0));
  printf("wrote %s\n", output);

done:
  linea_edit_release(edit);
  linea_surface_release(surface);
  return exit_code;
}
