// The steps `linea demo` runs on each embedded model, as one ordered table.
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "demo_models.h"
#include "surface_handle.h"

namespace linea_cli {

// What the steps of one model share: its surface, where files go, and its report entry.
struct DemoContext {
  DemoContext(const DemoModel& model_, std::filesystem::path out_dir_, std::ostream& out_)
      : model(model_), out_dir(std::move(out_dir_)), out(out_) {}

  const DemoModel& model;
  std::filesystem::path out_dir;
  std::ostream& out;
  int32_t refine_level = 3;
  int32_t feature_level = 2;  // the level each sweep feature's result is written at
  SurfaceHandle surface;
  nlohmann::ordered_json entry = nlohmann::ordered_json::object();

  // Writes level @p level to out_dir/@p file_name, prints one line and records the name.
  void write_level(const std::string& file_name, int32_t level);
};

struct DemoStep {
  const char* name;
  void (*run)(DemoContext& context);
};

// New demo features are added as new rows here; the driver in command_demo.cpp
// runs every row for every model, in order.
const std::vector<DemoStep>& demo_steps();

// Applies the patch's character line through linea_bspline_apply_character_line and
// writes out_dir/<name>.bspline (the deformed patch), <name>.obj (its tessellation),
// <name>.png (its Gaussian curvature) and <name>_charline.json (the report, with the
// keys of `linea charline --report`); returns the report with the files listed.
nlohmann::ordered_json apply_demo_character_line(const DemoPatch& patch,
                                                 const std::filesystem::path& out_dir,
                                                 std::ostream& out);

}  // namespace linea_cli
