// The demo's embedded default models, built in code so that `linea demo` needs no input file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace linea_cli {

struct DemoCrease {
  int32_t v0 = 0;
  int32_t v1 = 0;
  double sharpness = 0.0;
};

// A control mesh in the arrays linea_surface_create() takes, plus its creases.
struct DemoModel {
  std::string name;               // file stem of the outputs
  std::string description;        // one line for the console and the report
  std::vector<double> positions;  // 3 per vertex
  std::vector<int32_t> face_sizes;
  std::vector<int32_t> face_vertices;
  std::vector<DemoCrease> creases;
};

// A vase of revolution: 10 profile points revolved in 16 segments, open at the
// top, closed at the bottom by a fan of quads around a valence-8 pole.
DemoModel make_vase_model();

// A gently curved car-door-like panel: an open 8 × 6 quad grid with a
// semi-sharp character line across it.
DemoModel make_door_panel_model();

// Every model the demo runs, in order.
std::vector<DemoModel> demo_models();

}  // namespace linea_cli
