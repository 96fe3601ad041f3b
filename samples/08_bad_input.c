/* Sample 08: how Linea reports errors — every bad call returns a status and explains itself. */
#include <linea/linea.h>

#include <stdio.h>

/* Prints what a call that should fail returned; counts it as unexpected unless it failed
 * with `expected`. */
static int expect_failure(const char* what, linea_status status, linea_status expected) {
  if (status == LINEA_OK) {
    printf("UNEXPECTED: %s succeeded\n", what);
    return 1;
  }
  printf("%s\n  -> %s: %s\n", what, linea_status_name(status), linea_last_error_message());
  if (status != expected) {
    printf("UNEXPECTED: expected %s\n", linea_status_name(expected));
    return 1;
  }
  return 0;
}

int main(void) {
  /* Three triangles sharing the edge (0, 1): an edge with three faces is not manifold. */
  static const double positions[5 * 3] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  static const int32_t face_sizes[3] = {3, 3, 3};
  static const int32_t non_manifold[9] = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  static const int32_t out_of_range[9] = {0, 1, 2, 1, 0, 3, 0, 4, 7};
  linea_surface surface = NULL;
  size_t count = 0;
  double point[3];
  int unexpected = 0;

  unexpected += expect_failure(
      "linea_surface_create with an edge shared by three faces",
      linea_surface_create(NULL, positions, 5, face_sizes, 3, non_manifold, 9, &surface),
      LINEA_ERROR_INVALID_MESH);
  unexpected += expect_failure(
      "linea_surface_create with a vertex index past the end",
      linea_surface_create(NULL, positions, 5, face_sizes, 3, out_of_range, 9, &surface),
      LINEA_ERROR_INVALID_ARGUMENT);
  unexpected += expect_failure(
      "linea_surface_create with positions = NULL",
      linea_surface_create(NULL, NULL, 5, face_sizes, 3, non_manifold, 9, &surface),
      LINEA_ERROR_INVALID_ARGUMENT);
  if (surface != NULL) {
    printf("UNEXPECTED: a failed create wrote a handle\n");
    ++unexpected;
  }

  unexpected += expect_failure("linea_surface_refine on a NULL handle",
                               linea_surface_refine(NULL, 2), LINEA_ERROR_INVALID_HANDLE);
  unexpected += expect_failure("linea_surface_level_counts on a NULL handle",
                               linea_surface_level_counts(NULL, 0, &count, NULL, NULL),
                               LINEA_ERROR_INVALID_HANDLE);
  unexpected += expect_failure(
      "linea_surface_limit_evaluate on a NULL handle",
      linea_surface_limit_evaluate(NULL, 0, 0.5, 0.5, point, NULL, NULL, NULL),
      LINEA_ERROR_INVALID_HANDLE);
  unexpected += expect_failure("linea_surface_options_init(NULL)",
                               linea_surface_options_init(NULL), LINEA_ERROR_INVALID_ARGUMENT);

  linea_surface_release(NULL); /* releasing NULL is a no-op */

  if (unexpected != 0) {
    printf("%d call(s) did not fail as expected\n", unexpected);
    return 1;
  }
  printf("every bad call failed as expected\n");
  return 0;
}
