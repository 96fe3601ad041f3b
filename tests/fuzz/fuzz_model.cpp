// libFuzzer target: model files of surfaces and of B-spline surfaces, loaded, used and saved through the C API.
//
// Beyond "no crash": a model that loads must save, and its saved file must
// load back and save to the very same bytes (the format's round-trip promise).
#include <fstream>
#include <sstream>

#include "fuzz_file.h"

namespace {

std::string read_back(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The same promises for a B-spline model: it saves, and its saved file
// loads back and saves to the same bytes; undo and redo answer.
void use_bspline_model(const std::string& path) {
  linea_bspline b = nullptr;
  const linea_status status = linea_bspline_create_from_model(path.c_str(), &b);
  linea_fuzz::expect_message(status);
  if (status != LINEA_OK) return;
  size_t count = 0;
  if (linea_bspline_feature_count(b, &count) != LINEA_OK) std::abort();
  for (size_t i = 0; i < count; ++i) {
    linea_feature_info info;
    info.struct_size = sizeof(info);
    if (linea_bspline_feature_info(b, i, &info) != LINEA_OK) std::abort();
  }
  const std::string first = linea_fuzz::scratch_path("-b1.json");
  const std::string second = linea_fuzz::scratch_path("-b2.json");
  if (linea_bspline_save_model(b, first.c_str()) != LINEA_OK) std::abort();
  linea_bspline again = nullptr;
  if (linea_bspline_create_from_model(first.c_str(), &again) != LINEA_OK) std::abort();
  if (linea_bspline_save_model(again, second.c_str()) != LINEA_OK) std::abort();
  if (read_back(first) != read_back(second)) std::abort();
  std::remove(first.c_str());
  std::remove(second.c_str());
  if (count > 0) linea_fuzz::expect_message(linea_bspline_feature_suppress(b, count - 1, 1));
  linea_fuzz::expect_message(linea_bspline_undo(b));
  linea_fuzz::expect_message(linea_bspline_redo(b));
  linea_bspline_release(again);
  linea_bspline_release(b);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = linea_fuzz::scratch_path(".json");
  if (!linea_fuzz::write_file(path, data, size)) return 0;
  use_bspline_model(path);
  linea_surface s = nullptr;
  const linea_status status = linea_surface_create_from_model(path.c_str(), &s);
  linea_fuzz::expect_message(status);
  std::remove(path.c_str());
  if (status != LINEA_OK) return 0;
  size_t count = 0;
  if (linea_surface_feature_count(s, &count) != LINEA_OK) std::abort();
  for (size_t i = 0; i < count; ++i) {
    linea_feature_info info;
    info.struct_size = sizeof(info);
    if (linea_surface_feature_info(s, i, &info) != LINEA_OK) std::abort();
  }
  const std::string first = linea_fuzz::scratch_path("-1.json");
  const std::string second = linea_fuzz::scratch_path("-2.json");
  if (linea_surface_save_model(s, first.c_str()) != LINEA_OK) std::abort();
  linea_surface again = nullptr;
  if (linea_surface_create_from_model(first.c_str(), &again) != LINEA_OK) std::abort();
  if (linea_surface_save_model(again, second.c_str()) != LINEA_OK) std::abort();
  if (read_back(first) != read_back(second)) std::abort();
  std::remove(first.c_str());
  std::remove(second.c_str());
  // A host's next steps: undo what it can, redo, refine.
  if (count > 0) linea_fuzz::expect_message(linea_surface_feature_suppress(s, count - 1, 1));
  linea_fuzz::expect_message(linea_surface_undo(s));
  linea_fuzz::expect_message(linea_surface_redo(s));
  linea_surface_info info;
  info.struct_size = sizeof(info);
  if (linea_surface_get_info(s, &info) != LINEA_OK) std::abort();
  if (info.face_count <= 200) linea_fuzz::expect_message(linea_surface_refine(s, 1));
  linea_surface_release(again);
  linea_surface_release(s);
  return 0;
}
