/* Sample 04: a pattern: one bump definition inserted at several selections, all or none. */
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

/* Prints the vertices each member's edit removed, and releases the edits. */
static linea_status print_members(const char* what, linea_edit* edits, int count) {
  int k;
  linea_status status = LINEA_OK;
  for (k = 0; k < count && status == LINEA_OK; ++k) {
    int32_t removed[16];
    linea_edit_summary summary;
    size_t i;
    summary.struct_size = sizeof(summary);
    status = linea_edit_get_summary(edits[k], &summary);
    if (status == LINEA_OK && summary.removed_vertex_count > 16) status = LINEA_ERROR_INTERNAL;
    if (status == LINEA_OK)
      status = linea_edit_removed(edits[k], removed, summary.removed_vertex_count, NULL, 0);
    if (status != LINEA_OK) break;
    printf("%s member %d removed vertices:", what, k);
    for (i = 0; i < summary.removed_vertex_count; ++i) printf(" %d", (int)removed[i]);
    printf("\n");
  }
  for (k = 0; k < count; ++k) linea_edit_release(edits[k]);
  return status;
}

int main(void) {
  static const double section[3 * 3] = {-0.3, 0, 0, 0, 0, 0.2, 0.3, 0, 0};
  /* Two selections, one after the other: rows 1 and 4 from column 1 to column 4. */
  static const int32_t rows[8] = {1 * ROW + 1, 1 * ROW + 2, 1 * ROW + 3, 1 * ROW + 4,
                                  4 * ROW + 1, 4 * ROW + 2, 4 * ROW + 3, 4 * ROW + 4};
  static const size_t row_counts[2] = {4, 4};
  /* The first member of a generated pattern: row 1 from column 6 to column 8 ... */
  static const int32_t first[3] = {1 * ROW + 6, 1 * ROW + 7, 1 * ROW + 8};
  double positions[VERTICES * 3];
  int32_t face_sizes[FACES], face_vertices[FACES * 4];
  int exit_code = 0, c, r;
  linea_surface surface = NULL;
  linea_edit edits[2] = {NULL, NULL};
  linea_edit copies[3] = {NULL, NULL, NULL};
  linea_sweep_params params;
  linea_pattern_transform transform;
  linea_surface_info info;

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

  /* A bump vanishes at both ends of its path: its inner vertices are replaced. */
  TRY(linea_sweep_params_init(&params));
  params.feature_class = LINEA_FEATURE_BUMP;
  params.section_points = section;
  params.section_point_count = 3;
  TRY(linea_surface_insert_sweep_pattern(surface, &params, rows, row_counts, NULL, 2, edits,
                                         NULL));
  TRY(print_members("selected", edits, 2));

  /* ... and its copy three rows up. Each copy is moved by the transform, projected back
   * onto the surface and snapped onto an edge path. */
  params.directrix = first;
  params.directrix_count = 3;
  TRY(linea_pattern_transform_init(&transform));
  transform.kind = LINEA_PATTERN_TRANSLATION;
  transform.step[1] = 3.0;
  TRY(linea_surface_insert_sweep_generated_pattern(surface, &params, 2, &transform, copies,
                                                   NULL));
  TRY(print_members("generated", copies, 2));

  info.struct_size = sizeof(info);
  TRY(linea_surface_get_info(surface, &info));
  printf("surface: %zu vertices, %zu faces, Euler characteristic %d\n", info.vertex_count,
         info.face_count, (int)info.euler_characteristic);

done:
  linea_surface_release(surface);
  return exit_code;
}
