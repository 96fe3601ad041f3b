/* Sample 06: a character line on a B-spline surface by the Force Density Method. */
#include <linea/linea.h>

#include <math.h>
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

enum { N = 12, LIMITING_POINTS = 48 };

int main(int argc, char** argv) {
  const char* output = argc > 1 ? argv[1] : "charline.bspline";
  const double extent = 10.0, radius = 3.5, pi = 3.14159265358979323846;
  /* The line the surface must carry: 0.3 above the flat patch, across its middle. */
  static const double target[3 * 3] = {4.0, 5.0, 0.3, 5.0, 5.0, 0.3, 6.0, 5.0, 0.3};
  double net[N * N * 3], limiting[(LIMITING_POINTS + 1) * 3], before[N * N * 3];
  double position[3], gaussian = 0.0, mean = 0.0;
  int exit_code = 0, i, j, k, moved = 0, moved_outside = 0;
  linea_bspline surface = NULL;
  linea_charline_params params;
  linea_charline_report report;

  /* A flat bicubic patch over [0, 10]^2: control point (i, j) at index i * N + j. */
  for (i = 0; i < N; ++i)
    for (j = 0; j < N; ++j) {
      net[3 * (i * N + j)] = extent * i / (N - 1);
      net[3 * (i * N + j) + 1] = extent * j / (N - 1);
      net[3 * (i * N + j) + 2] = 0.0;
    }
  TRY(linea_bspline_create(3, 3, N, N, NULL, 0, NULL, 0, net, NULL, &surface));

  /* The limiting line: a closed circle (last point repeats the first) around the area
   * that may move; outside it the surface stays as it is. */
  for (k = 0; k <= LIMITING_POINTS; ++k) {
    const double t = 2.0 * pi * (k % LIMITING_POINTS) / LIMITING_POINTS;
    limiting[3 * k] = 5.0 + radius * cos(t);
    limiting[3 * k + 1] = 5.0 + radius * sin(t);
    limiting[3 * k + 2] = 0.0;
  }

  TRY(linea_charline_params_init(&params));
  params.target = target;
  params.target_count = 3;
  params.limiting = limiting;
  params.limiting_count = LIMITING_POINTS + 1;
  params.target_points = 5; /* a short line over three spans: more would be dependent */
  params.knots_auto = 0;
  memset(&report, 0, sizeof(report)); /* no per-line array: lines = NULL */
  report.struct_size = sizeof(report);
  TRY(linea_bspline_control_points(surface, before, N * N));
  TRY(linea_bspline_apply_character_line(surface, &params, &report));
  printf("target deviation %.3g, limiting deviation %.3g (relative to the net's diagonal)\n",
         report.target_relative_deviation, report.limiting_relative_deviation);
  printf("constraints %d on the target, %d on the limiting line; %d free nodes, %d knots added\n",
         (int)report.target_constraints, (int)report.limiting_constraints,
         (int)report.free_nodes, (int)report.knots_added);

  /* The control points that moved all lie inside the limiting circle (widened by the
   * reach of a cubic's support). */
  TRY(linea_bspline_control_points(surface, net, N * N));
  for (k = 0; k < N * N; ++k)
    if (net[3 * k] != before[3 * k] || net[3 * k + 1] != before[3 * k + 1] ||
        net[3 * k + 2] != before[3 * k + 2]) {
      ++moved;
      if (hypot(before[3 * k] - 5.0, before[3 * k + 1] - 5.0) > radius + 3 * extent / (N - 1))
        ++moved_outside;
    }
  printf("control points moved: %d of %d, outside the area: %d\n", moved, N * N, moved_outside);

  TRY(linea_bspline_evaluate(surface, 0.5, 0.5, position, NULL, NULL, NULL, &gaussian, &mean));
  printf("height at the centre: %.6f\n", position[2]);

  TRY(linea_bspline_write_file(surface, output, 0));
  printf("wrote %s\n", output);

done:
  linea_bspline_release(surface);
  return exit_code;
}
