// libFuzzer target: the linea-bspline text format (docs/bspline-format.md), read and used through the C API.
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = linea_fuzz::scratch_path(".bspline");
  if (!linea_fuzz::write_file(path, data, size)) return 0;
  linea_bspline s = nullptr;
  const linea_status status = linea_bspline_create_from_file(path.c_str(), &s);
  linea_fuzz::expect_message(status);
  std::remove(path.c_str());
  if (status != LINEA_OK) return 0;
  int32_t du = 0, dv = 0, nu = 0, nv = 0;
  if (linea_bspline_get_counts(s, &du, &dv, &nu, &nv) != LINEA_OK) std::abort();
  double p[3], d_u[3], d_v[3], n[3], k = 0, h = 0;
  // Corners and the middle of the usual [0,1] domain; outside a domain must be refused, not crash.
  const double params[][2] = {{0, 0}, {1, 1}, {0.5, 0.5}, {0.25, 0.75}};
  for (const auto& uv : params)
    linea_fuzz::expect_message(linea_bspline_evaluate(s, uv[0], uv[1], p, d_u, d_v, n, &k, &h));
  linea_bspline copy = nullptr;
  if (linea_bspline_clone(s, &copy) != LINEA_OK) std::abort();
  linea_bspline_release(copy);
  linea_bspline_release(s);
  return 0;
}
