// Bad input to every feature-model entry point: a status, a message naming the parameter, nothing changed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "capi/model_test_support.h"

namespace linea::test {
namespace {

void expect_refused(linea_status got, linea_status expected, const std::string& needle) {
  EXPECT_EQ(got, expected) << linea_status_name(got) << ": " << linea_last_error_message();
  const std::string message = linea_last_error_message();
  EXPECT_NE(message.find(needle), std::string::npos) << "message: " << message;
}

// A modelled surface with a control-point move as its last entry, and handles that are not it.
struct Fixture : ::testing::Test {
  linea_surface s = modelled_surface();
  linea_surface released = nullptr;
  linea_diagnostics other_kind = nullptr;
  Fingerprint before;

  Fixture() {
    const double p[3] = {11.0, 1.0, 0.5};
    EXPECT_EQ(linea_surface_move_vertex(s, model_vertex(11, 1), p), LINEA_OK);
    released = create(grid(2, 2, bumpy_height));
    linea_surface_release(released);
    RibSpec bad(2, 2, 8, -1.0);
    EXPECT_EQ(linea_surface_check_sweep(s, &bad.params, &other_kind), LINEA_OK);
    before = fingerprint(s);
  }
  ~Fixture() override {
    linea_diagnostics_release(other_kind);
    linea_surface_release(s);
  }
  void expect_unchanged() { EXPECT_TRUE(fingerprint(s) == before); }
  // The same call with a NULL, a released and a wrong-kind surface handle.
  void expect_handle_checked(const std::function<linea_status(linea_surface)>& call) {
    expect_refused(call(nullptr), LINEA_ERROR_INVALID_HANDLE, "surface");
    expect_refused(call(released), LINEA_ERROR_INVALID_HANDLE, "surface");
    expect_refused(call(reinterpret_cast<linea_surface>(other_kind)), LINEA_ERROR_INVALID_HANDLE, "surface");
    expect_unchanged();
  }
};

linea_feature_info sized_info() {
  linea_feature_info info;
  std::memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  return info;
}

TEST_F(Fixture, FeatureCount) {
  std::size_t n = 0;
  expect_handle_checked([&](linea_surface h) { return linea_surface_feature_count(h, &n); });
  expect_refused(linea_surface_feature_count(s, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "count");
  expect_unchanged();
}

TEST_F(Fixture, FeatureInfo) {
  linea_feature_info info = sized_info();
  expect_handle_checked([&](linea_surface h) { return linea_surface_feature_info(h, 0, &info); });
  expect_refused(linea_surface_feature_info(s, 4, &info), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_surface_feature_info(s, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "info");
  info.struct_size = 3;
  expect_refused(linea_surface_feature_info(s, 0, &info), LINEA_ERROR_INVALID_ARGUMENT, "info.struct_size");
  expect_unchanged();
}

TEST_F(Fixture, FeatureVertices) {
  std::vector<int32_t> out(7);
  expect_handle_checked([&](linea_surface h) { return linea_surface_feature_vertices(h, 0, out.data(), 7); });
  expect_refused(linea_surface_feature_vertices(s, 9, out.data(), 7), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_surface_feature_vertices(s, 0, nullptr, 7), LINEA_ERROR_INVALID_ARGUMENT, "vertices");
  expect_refused(linea_surface_feature_vertices(s, 0, out.data(), 6), LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  expect_unchanged();
}

TEST_F(Fixture, FeatureParams) {
  linea_sweep_params p;
  expect_handle_checked([&](linea_surface h) { return linea_surface_feature_params(h, 0, &p); });
  expect_refused(linea_surface_feature_params(s, 4, &p), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_surface_feature_params(s, 3, &p), LINEA_ERROR_INVALID_ARGUMENT, "index");  // a vertex move
  expect_refused(linea_surface_feature_params(s, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "params");
  expect_unchanged();
}

TEST_F(Fixture, FeatureDiagnostics) {
  linea_diagnostics d = nullptr;
  expect_handle_checked([&](linea_surface h) { return linea_surface_feature_diagnostics(h, 0, &d); });
  expect_refused(linea_surface_feature_diagnostics(s, 4, &d), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_surface_feature_diagnostics(s, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "diagnostics");
  EXPECT_EQ(d, nullptr);
  expect_unchanged();
}

TEST_F(Fixture, FeatureSetParams) {
  RibSpec rib(2, 2, 8, 1.2);
  expect_handle_checked([&](linea_surface h) { return linea_surface_feature_set_params(h, 0, &rib.params, nullptr); });
  expect_refused(linea_surface_feature_set_params(s, 4, &rib.params, nullptr), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_surface_feature_set_params(s, 3, &rib.params, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "index");
  expect_refused(linea_surface_feature_set_params(s, 0, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "params");
  linea_sweep_params copy = rib.params;
  copy.struct_size = 1;
  expect_refused(linea_surface_feature_set_params(s, 0, &copy, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "params.struct_size");
  copy = rib.params;
  copy.section_points = nullptr;
  expect_refused(linea_surface_feature_set_params(s, 0, &copy, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "params.section_points");
  copy = rib.params;
  copy.k = std::nan("");
  expect_refused(linea_surface_feature_set_params(s, 0, &copy, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "k");
  copy = rib.params;
  const int32_t far_away[] = {100000, 100001};
  copy.directrix = far_away;
  copy.directrix_count = 2;
  expect_refused(linea_surface_feature_set_params(s, 0, &copy, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "directrix");
  expect_unchanged();
}

TEST_F(Fixture, FeatureSuppress) {
  expect_handle_checked([&](linea_surface h) { return linea_surface_feature_suppress(h, 0, 1); });
  expect_refused(linea_surface_feature_suppress(s, 4, 1), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_unchanged();
}

TEST_F(Fixture, FeatureDelete) {
  expect_handle_checked([&](linea_surface h) { return linea_surface_feature_delete(h, 0); });
  expect_refused(linea_surface_feature_delete(s, 4), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_surface_feature_delete(s, static_cast<size_t>(-1)), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_unchanged();
}

TEST_F(Fixture, FeatureMove) {
  expect_handle_checked([&](linea_surface h) { return linea_surface_feature_move(h, 0, 1); });
  expect_refused(linea_surface_feature_move(s, 4, 0), LINEA_ERROR_OUT_OF_RANGE, "from");
  expect_refused(linea_surface_feature_move(s, 0, 4), LINEA_ERROR_OUT_OF_RANGE, "to");
  expect_unchanged();
}

TEST_F(Fixture, MoveVertex) {
  const double p[3] = {1, 1, 1};
  expect_handle_checked([&](linea_surface h) { return linea_surface_move_vertex(h, 0, p); });
  expect_refused(linea_surface_move_vertex(s, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "position");
  expect_refused(linea_surface_move_vertex(s, -1, p), LINEA_ERROR_OUT_OF_RANGE, "vertex");
  expect_refused(linea_surface_move_vertex(s, 1 << 30, p), LINEA_ERROR_OUT_OF_RANGE, "vertex");
  const double nan[3] = {0, std::nan(""), 0};
  expect_refused(linea_surface_move_vertex(s, 0, nan), LINEA_ERROR_INVALID_ARGUMENT, "position");
  const double inf[3] = {HUGE_VAL, 0, 0};
  expect_refused(linea_surface_move_vertex(s, 0, inf), LINEA_ERROR_INVALID_ARGUMENT, "position");
  expect_unchanged();
}

TEST_F(Fixture, UndoRedoAndCounts) {
  expect_handle_checked([&](linea_surface h) { return linea_surface_undo(h); });
  expect_handle_checked([&](linea_surface h) { return linea_surface_redo(h); });
  std::size_t u = 0, r = 0;
  expect_handle_checked([&](linea_surface h) { return linea_surface_undo_count(h, &u, &r); });
  expect_refused(linea_surface_redo(s), LINEA_ERROR_OUT_OF_RANGE, "surface");
  expect_unchanged();
  SurfaceGuard fresh{create(grid(3, 3, bumpy_height))};
  expect_refused(linea_surface_undo(fresh.s), LINEA_ERROR_OUT_OF_RANGE, "surface");
  expect_refused(linea_surface_redo(fresh.s), LINEA_ERROR_OUT_OF_RANGE, "surface");
}

TEST_F(Fixture, SaveModel) {
  const std::string path = ::testing::TempDir() + "linea_bad_save.json";
  expect_handle_checked([&](linea_surface h) { return linea_surface_save_model(h, path.c_str()); });
  expect_refused(linea_surface_save_model(s, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_surface_save_model(s, "/nonexistent-dir/model.json"), LINEA_ERROR_IO, "/nonexistent-dir/model.json");
  expect_unchanged();
}

// A valid model file's text, mutated one field at a time below.
std::string saved_model_text(linea_surface s) {
  const std::string path = ::testing::TempDir() + "linea_good_model.json";
  EXPECT_EQ(linea_surface_save_model(s, path.c_str()), LINEA_OK);
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  std::remove(path.c_str());
  return text.str();
}

linea_status load_text(const std::string& text, linea_surface* out) {
  const std::string path = ::testing::TempDir() + "linea_bad_model.json";
  std::ofstream(path, std::ios::binary) << text;
  const linea_status status = linea_surface_create_from_model(path.c_str(), out);
  std::remove(path.c_str());
  return status;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST_F(Fixture, CreateFromModel) {
  linea_surface out = nullptr;
  expect_refused(linea_surface_create_from_model(nullptr, &out), LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_surface_create_from_model("x.json", nullptr), LINEA_ERROR_INVALID_ARGUMENT, "out");
  expect_refused(linea_surface_create_from_model("/nonexistent-dir/m.json", &out), LINEA_ERROR_IO, "m.json");
  EXPECT_EQ(out, nullptr);
}

// Every malformed field of a model file gives its own error naming it, and no surface.
TEST_F(Fixture, EveryMalformedModelFieldGivesItsOwnError) {
  const std::string good = saved_model_text(s);
  linea_surface out = nullptr;
  ASSERT_EQ(load_text(good, &out), LINEA_OK) << linea_last_error_message();
  linea_surface_release(out);
  struct Case {
    std::string from, to;
    linea_status status;
    std::string needle;
  };
  const std::vector<Case> cases{
      {"{", "[", LINEA_ERROR_PARSE, "not JSON"},
      {"\"linea-model\"", "\"other\"", LINEA_ERROR_PARSE, "format"},
      {"\"version\": 1", "\"version\": 2", LINEA_ERROR_UNSUPPORTED, "version: 2"},
      {"\"version\": 1", "\"version\": \"1\"", LINEA_ERROR_PARSE, "version: expected an integer"},
      {"\"scheme\":\"catmull_clark\"", "\"scheme\":\"butterfly\"", LINEA_ERROR_PARSE, "options.scheme"},
      {"\"boundary\":\"edge_and_corner\"", "\"boundary\":3", LINEA_ERROR_PARSE, "options.boundary"},
      {"\"positions\":[[0.0,", "\"positions\":[[\"a\",", LINEA_ERROR_PARSE, "base.positions[0][0]"},
      {"\"positions\":[[", "\"positions\":[[1,", LINEA_ERROR_PARSE, "base.positions[0]: expected 3"},
      {"\"faces\":[[0,", "\"faces\":[[0.5,", LINEA_ERROR_PARSE, "base.faces[0][0]"},
      {"\"faces\":[[0,", "\"faces\":[[9999,", LINEA_ERROR_INVALID_ARGUMENT, "base:"},
      {"\"creases\":[]", "\"creases\":[[0,1]]", LINEA_ERROR_PARSE, "base.creases[0]"},
      {"\"corners\":[]", "\"corners\":{}", LINEA_ERROR_PARSE, "base.corners"},
      {"\"holes\":[]", "\"holes\":[true]", LINEA_ERROR_PARSE, "base.holes[0]"},
      {"\"next_id\": 5", "\"next_id\": 3", LINEA_ERROR_PARSE, "features[2].id: must be below next_id"},
      {"\"id\":2", "\"id\":1", LINEA_ERROR_PARSE, "features[1].id: repeats"},
      {"\"id\":1", "\"id\":0", LINEA_ERROR_PARSE, "features[0].id"},
      {"\"kind\":\"sweep\"", "\"kind\":\"loft\"", LINEA_ERROR_PARSE, "features[0].kind"},
      {"\"suppressed\":false", "\"suppressed\":0", LINEA_ERROR_PARSE, "features[0].suppressed"},
      {"\"class\":\"rib\"", "\"class\":\"fin\"", LINEA_ERROR_PARSE, "features[0].class"},
      {"\"points\":[[-0.2,", "\"points\":[[null,", LINEA_ERROR_PARSE, "features[0].section.points[0][0]"},
      {"\"kind\":\"polyline\"", "\"kind\":\"nurbs\"", LINEA_ERROR_PARSE, "features[0].section.kind"},
      {"\"vertices\":[[0,", "\"vertices\":[[-1,", LINEA_ERROR_PARSE, "features[0].directrix.vertices[0][0]"},
      {"\"vertices\":[[0,", "\"vertices\":[[0,1,", LINEA_ERROR_PARSE, "features[0].directrix.vertices[0]"},
      {"\"snap_tolerance\":0.0", "\"snap_tolerance\":[]", LINEA_ERROR_PARSE, "features[0].directrix.snap_tolerance"},
      {"\"behaviour\":\"constant\"", "\"behaviour\":\"wavy\"", LINEA_ERROR_PARSE, "features[0].scaling.behaviour"},
      {"\"k\":1.0", "\"k\":\"big\"", LINEA_ERROR_PARSE, "features[0].scaling.k"},
      {"\"portions\":[]", "\"portions\":[{\"start\":0}]", LINEA_ERROR_PARSE, "features[0].scaling.portions[0].law"},
      {"\"alpha\":1.0", "\"alpha\":null", LINEA_ERROR_PARSE, "features[0].scaling.alpha"},
      {"\"scale_width\":true", "\"scale_width\":1", LINEA_ERROR_PARSE, "features[0].scaling.scale_width"},
      {"\"insertion_level\":-1", "\"insertion_level\":-1.5", LINEA_ERROR_PARSE, "features[0].insertion_level"},
      {",\"crease_sharpness\":0.0", "", LINEA_ERROR_PARSE, "features[0].crease_sharpness: missing"},
      {"\"vertex\":[0,", "\"vertex\":[\"0\",", LINEA_ERROR_PARSE, "features[3].vertex[0]"},
      {"\"position\":[11.0", "\"position\":[11.0,2", LINEA_ERROR_PARSE, "features[3].position"},
  };
  for (const Case& c : cases) {
    out = nullptr;
    expect_refused(load_text(replaced(good, c.from, c.to), &out), c.status, c.needle);
    EXPECT_EQ(out, nullptr) << c.needle;
  }
}

}  // namespace
}  // namespace linea::test
