/* Sample 01: load a mesh file, refine it with OpenSubdiv, save a refined level. */
#include <linea/linea.h>

#include <stdio.h>
#include <stdlib.h>

/* Prints the failed call, its status and Linea's message; every sample does the same. */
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

int main(int argc, char** argv) {
  int exit_code = 0;
  linea_surface surface = NULL;
  linea_surface_info info;
  size_t vertex_count = 0, face_count = 0, face_vertex_count = 0;
  double centre[3];
  int32_t level;

  if (argc != 4) {
    fprintf(stderr, "usage: %s INPUT.obj|ply|off OUTPUT.obj|ply|off|stl LEVEL\n", argv[0]);
    return 2;
  }
  level = (int32_t)atoi(argv[3]);
  printf("Linea %s (header %d.%d.%d)\n", linea_version(), LINEA_VERSION_MAJOR,
         LINEA_VERSION_MINOR, LINEA_VERSION_PATCH);
  if (linea_version_number() / 10000 != LINEA_VERSION_MAJOR) {
    fprintf(stderr, "library ABI %d does not match header ABI %d\n",
            (int)(linea_version_number() / 10000), LINEA_VERSION_MAJOR);
    return 1;
  }

  /* OBJ files may carry OpenSubdiv's `t crease` and `t corner` tags: they are kept. */
  TRY(linea_surface_create_from_file(argv[1], NULL, &surface));
  info.struct_size = sizeof(info);
  TRY(linea_surface_get_info(surface, &info));
  printf("control mesh: %zu vertices, %zu faces, %zu edges, Euler characteristic %d, "
         "%zu creased edges\n",
         info.vertex_count, info.face_count, info.edge_count, (int)info.euler_characteristic,
         info.crease_edge_count);

  TRY(linea_surface_refine(surface, level));
  TRY(linea_surface_level_counts(surface, level, &vertex_count, &face_count, &face_vertex_count));
  printf("level %d: %zu vertices, %zu faces\n", (int)level, vertex_count, face_count);

  /* The exact limit surface at the centre of control face 0. */
  TRY(linea_surface_limit_evaluate(surface, 0, 0.5, 0.5, centre, NULL, NULL, NULL));
  printf("limit point at the centre of face 0: %.6f %.6f %.6f\n", centre[0], centre[1], centre[2]);

  TRY(linea_surface_write_file(surface, argv[2], level));
  printf("wrote %s\n", argv[2]);

done:
  linea_surface_release(surface);
  return exit_code;
}
