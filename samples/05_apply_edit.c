/* Sample 05: read back a topology edit and apply it to the host's own mesh arrays. */
#include <linea/linea.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

enum { NX = 10, NY = 6, ROW = NX + 1, MAX_FACE = 16 };

/* The host's own mesh: how a modeller might keep it, not Linea's layout. */
typedef struct host_mesh {
  size_t vertex_count, face_count;
  double (*points)[3];
  int32_t* loop_size;
  int32_t (*loops)[MAX_FACE];
} host_mesh;

static void host_free(host_mesh* m) {
  free(m->points);
  free(m->loop_size);
  free(m->loops);
  memset(m, 0, sizeof(*m));
}

static int host_alloc(host_mesh* m, size_t vertex_count, size_t face_count) {
  m->vertex_count = vertex_count;
  m->face_count = face_count;
  m->points = calloc(vertex_count + 1, sizeof(*m->points));
  m->loop_size = calloc(face_count + 1, sizeof(*m->loop_size));
  m->loops = calloc(face_count + 1, sizeof(*m->loops));
  return m->points != NULL && m->loop_size != NULL && m->loops != NULL;
}

/* Applies an edit to the host mesh in place of rebuilding it (docs/c-api.md): removed
 * elements go, kept ones keep their index unless listed as moved, added ones are put at
 * their new indices with their positions and loops (already in new indices). */
static linea_status host_apply(host_mesh* mesh, linea_edit edit) {
  linea_edit_summary s;
  host_mesh next = {0, 0, NULL, NULL, NULL};
  int32_t *removed_v = NULL, *removed_f = NULL, *vertex_map = NULL, *face_map = NULL;
  int32_t *from_v = NULL, *to_v = NULL, *from_f = NULL, *to_f = NULL;
  int32_t *added_v = NULL, *added_f = NULL, *added_sizes = NULL, *added_loops = NULL;
  double* added_points = NULL;
  linea_status status;
  size_t i, j, at;

  s.struct_size = sizeof(s);
  status = linea_edit_get_summary(edit, &s);
  if (status != LINEA_OK) return status;
  if (s.vertices_before != mesh->vertex_count || s.faces_before != mesh->face_count)
    return LINEA_ERROR_INVALID_ARGUMENT;
  removed_v = malloc((s.removed_vertex_count + 1) * sizeof(int32_t));
  removed_f = malloc((s.removed_face_count + 1) * sizeof(int32_t));
  from_v = malloc((s.moved_vertex_count + 1) * sizeof(int32_t));
  to_v = malloc((s.moved_vertex_count + 1) * sizeof(int32_t));
  from_f = malloc((s.moved_face_count + 1) * sizeof(int32_t));
  to_f = malloc((s.moved_face_count + 1) * sizeof(int32_t));
  added_v = malloc((s.added_vertex_count + 1) * sizeof(int32_t));
  added_points = malloc((s.added_vertex_count + 1) * 3 * sizeof(double));
  added_f = malloc((s.added_face_count + 1) * sizeof(int32_t));
  added_sizes = malloc((s.added_face_count + 1) * sizeof(int32_t));
  added_loops = malloc((s.added_face_vertex_count + 1) * sizeof(int32_t));
  vertex_map = malloc((s.vertices_before + 1) * sizeof(int32_t));
  face_map = malloc((s.faces_before + 1) * sizeof(int32_t));
  if (!removed_v || !removed_f || !from_v || !to_v || !from_f || !to_f || !added_v ||
      !added_points || !added_f || !added_sizes || !added_loops || !vertex_map || !face_map ||
      !host_alloc(&next, s.vertices_after, s.faces_after)) {
    status = LINEA_ERROR_OUT_OF_MEMORY;
    goto done;
  }
  if ((status = linea_edit_removed(edit, removed_v, s.removed_vertex_count, removed_f,
                                   s.removed_face_count)) != LINEA_OK ||
      (status = linea_edit_moved(edit, from_v, to_v, s.moved_vertex_count, from_f, to_f,
                                 s.moved_face_count)) != LINEA_OK ||
      (status = linea_edit_added_vertices(edit, added_v, added_points, s.added_vertex_count)) !=
          LINEA_OK ||
      (status = linea_edit_added_faces(edit, added_f, added_sizes, s.added_face_count,
                                       added_loops, s.added_face_vertex_count)) != LINEA_OK)
    goto done;

  /* Old index -> new index (-1: removed) for vertices and faces. */
  for (i = 0; i < s.vertices_before; ++i) vertex_map[i] = (int32_t)i;
  for (i = 0; i < s.faces_before; ++i) face_map[i] = (int32_t)i;
  for (i = 0; i < s.removed_vertex_count; ++i) vertex_map[removed_v[i]] = -1;
  for (i = 0; i < s.removed_face_count; ++i) face_map[removed_f[i]] = -1;
  for (i = 0; i < s.moved_vertex_count; ++i) vertex_map[from_v[i]] = to_v[i];
  for (i = 0; i < s.moved_face_count; ++i) face_map[from_f[i]] = to_f[i];

  /* Kept elements, at their (possibly new) index; kept loops renamed. */
  for (i = 0; i < s.vertices_before; ++i)
    if (vertex_map[i] >= 0) memcpy(next.points[vertex_map[i]], mesh->points[i], sizeof(double[3]));
  for (i = 0; i < s.faces_before; ++i) {
    const int32_t f = face_map[i];
    if (f < 0) continue;
    next.loop_size[f] = mesh->loop_size[i];
    for (j = 0; j < (size_t)mesh->loop_size[i]; ++j)
      next.loops[f][j] = vertex_map[mesh->loops[i][j]];
  }
  /* Added elements. */
  for (i = 0; i < s.added_vertex_count; ++i)
    memcpy(next.points[added_v[i]], added_points + 3 * i, sizeof(double[3]));
  for (i = 0, at = 0; i < s.added_face_count; ++i) {
    if (added_sizes[i] > MAX_FACE) {
      status = LINEA_ERROR_UNSUPPORTED; /* a face larger than this host allows */
      goto done;
    }
    next.loop_size[added_f[i]] = added_sizes[i];
    for (j = 0; j < (size_t)added_sizes[i]; ++j) next.loops[added_f[i]][j] = added_loops[at++];
  }
  printf("applied: %zu vertices removed, %zu added, %zu moved; %zu faces removed, %zu added, "
         "%zu moved\n",
         s.removed_vertex_count, s.added_vertex_count, s.moved_vertex_count,
         s.removed_face_count, s.added_face_count, s.moved_face_count);
  host_free(mesh);
  *mesh = next;
  next.points = NULL;
  next.loop_size = NULL;
  next.loops = NULL;

done:
  host_free(&next);
  free(removed_v); free(removed_f); free(from_v); free(to_v); free(from_f); free(to_f);
  free(added_v); free(added_points); free(added_f); free(added_sizes); free(added_loops);
  free(vertex_map); free(face_map);
  return status;
}

/* 0 when the host mesh is exactly Linea's control mesh (same indices, same doubles). */
static int host_differs(const host_mesh* m, linea_surface surface) {
  size_t vertex_count = 0, face_count = 0, face_vertex_count = 0, i, j, at = 0;
  double* points;
  int32_t *sizes, *loops;
  int differs = 0;
  if (linea_surface_level_counts(surface, 0, &vertex_count, &face_count, &face_vertex_count) !=
          LINEA_OK ||
      vertex_count != m->vertex_count || face_count != m->face_count)
    return 1;
  points = malloc(3 * vertex_count * sizeof(double));
  sizes = malloc(face_count * sizeof(int32_t));
  loops = malloc(face_vertex_count * sizeof(int32_t));
  if (!points || !sizes || !loops ||
      linea_surface_level_positions(surface, 0, points, vertex_count) != LINEA_OK ||
      linea_surface_level_faces(surface, 0, sizes, face_count, loops, face_vertex_count) !=
          LINEA_OK)
    differs = 1;
  for (i = 0; !differs && i < vertex_count; ++i)
    differs = memcmp(points + 3 * i, m->points[i], sizeof(double[3])) != 0;
  for (i = 0; !differs && i < face_count; ++i) {
    differs = sizes[i] != m->loop_size[i];
    for (j = 0; !differs && j < (size_t)sizes[i]; ++j) differs = loops[at++] != m->loops[i][j];
  }
  free(points);
  free(sizes);
  free(loops);
  return differs;
}

int main(void) {
  static const double tent[4 * 3] = {-0.3, 0, 0, -0.15, 0, 0.4, 0.15, 0, 0.4, 0.3, 0, 0};
  static const int32_t row3[7] = {3 * ROW + 2, 3 * ROW + 3, 3 * ROW + 4, 3 * ROW + 5,
                                  3 * ROW + 6, 3 * ROW + 7, 3 * ROW + 8};
  static const int32_t short_path[3] = {1 * ROW + 4, 1 * ROW + 5, 1 * ROW + 6};
  host_mesh mesh = {0, 0, NULL, NULL, NULL};
  double* positions = NULL;
  int32_t *face_sizes = NULL, *face_vertices = NULL;
  int exit_code = 0, c, r, f;
  linea_surface surface = NULL;
  linea_edit edit = NULL;
  linea_sweep_params params;

  /* The host's grid, in its own arrays ... */
  if (!host_alloc(&mesh, ROW * (NY + 1), NX * NY)) return 1;
  for (r = 0; r <= NY; ++r)
    for (c = 0; c <= NX; ++c) {
      mesh.points[r * ROW + c][0] = c;
      mesh.points[r * ROW + c][1] = r;
      mesh.points[r * ROW + c][2] = 0.1 * c * r / (NX * NY); /* gently warped */
    }
  for (r = 0; r < NY; ++r)
    for (c = 0; c < NX; ++c) {
      const int32_t a = r * ROW + c;
      const int32_t loop[4] = {a, a + 1, a + ROW + 1, a + ROW};
      mesh.loop_size[r * NX + c] = 4;
      memcpy(mesh.loops[r * NX + c], loop, sizeof(loop));
    }
  /* ... handed to Linea as flat arrays. */
  positions = malloc(3 * mesh.vertex_count * sizeof(double));
  face_sizes = malloc(mesh.face_count * sizeof(int32_t));
  face_vertices = malloc(4 * mesh.face_count * sizeof(int32_t));
  if (!positions || !face_sizes || !face_vertices) {
    exit_code = 1;
    goto done;
  }
  memcpy(positions, mesh.points, 3 * mesh.vertex_count * sizeof(double));
  for (f = 0; f < (int)mesh.face_count; ++f) {
    face_sizes[f] = 4;
    memcpy(face_vertices + 4 * f, mesh.loops[f], 4 * sizeof(int32_t));
  }
  TRY(linea_surface_create(NULL, positions, mesh.vertex_count, face_sizes, mesh.face_count,
                           face_vertices, 4 * mesh.face_count, &surface));

  /* Two features, each applied to the host mesh through its edit. */
  TRY(linea_sweep_params_init(&params));
  params.section_points = tent;
  params.section_point_count = 4;
  params.feature_class = LINEA_FEATURE_RIB;
  params.directrix = row3;
  params.directrix_count = 7;
  TRY(linea_surface_insert_sweep(surface, &params, &edit, NULL));
  TRY(host_apply(&mesh, edit));
  linea_edit_release(edit);
  edit = NULL;

  params.feature_class = LINEA_FEATURE_CAVITY;
  params.directrix = short_path;
  params.directrix_count = 3;
  TRY(linea_surface_insert_sweep(surface, &params, &edit, NULL));
  TRY(host_apply(&mesh, edit));

  if (host_differs(&mesh, surface)) {
    printf("the host mesh differs from Linea's control mesh\n");
    exit_code = 1;
  } else {
    printf("host mesh matches Linea's control mesh: %zu vertices, %zu faces\n",
           mesh.vertex_count, mesh.face_count);
  }

done:
  free(positions);
  free(face_sizes);
  free(face_vertices);
  host_free(&mesh);
  linea_edit_release(edit);
  linea_surface_release(surface);
  return exit_code;
}
