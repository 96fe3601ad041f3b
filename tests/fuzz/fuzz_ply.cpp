// libFuzzer target: the PLY reader (ASCII and binary), through linea_surface_create_from_file.
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  linea_fuzz::load_mesh_file(data, size, ".ply");
  return 0;
}
