// Shared by the file fuzzers: the input becomes a file with the right extension, read through the C API.
#pragma once

#include <linea/linea.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace linea_fuzz {

// One file per process (libFuzzer workers are processes), in $TMPDIR or /tmp.
inline std::string scratch_path(const char* extension) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/linea-fuzz-" + std::to_string(getpid()) +
         extension;
}

inline bool write_file(const std::string& path, const uint8_t* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

// A failed call must leave a message; anything else is a finding.
inline void expect_message(linea_status status) {
  if (status != LINEA_OK && linea_last_error_message()[0] == '\0') std::abort();
}

// Loads a mesh file and, when it loads, exercises what a host does next:
// info, creases, refinement (bounded so that a big input stays fast), limit points.
inline void load_mesh_file(const uint8_t* data, size_t size, const char* extension) {
  const std::string path = scratch_path(extension);
  if (!write_file(path, data, size)) return;
  linea_surface s = nullptr;
  const linea_status status = linea_surface_create_from_file(path.c_str(), nullptr, &s);
  expect_message(status);
  std::remove(path.c_str());
  if (status != LINEA_OK) return;
  linea_surface_info info;
  info.struct_size = sizeof(info);
  if (linea_surface_get_info(s, &info) != LINEA_OK) std::abort();
  size_t creases = 0;
  if (linea_surface_level_crease_count(s, 0, &creases) != LINEA_OK) std::abort();
  if (info.face_count <= 200) {
    expect_message(linea_surface_refine(s, 2));
    size_t nv = 0, nf = 0, nfv = 0;
    if (linea_surface_level_counts(s, 0, &nv, &nf, &nfv) != LINEA_OK) std::abort();
    double* positions = new double[3 * nv + 3];
    expect_message(linea_surface_limit_points(s, 0, positions, nullptr, nv));
    delete[] positions;
  }
  linea_surface_release(s);
}

}  // namespace linea_fuzz
