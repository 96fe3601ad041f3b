// The demo's embedded default models, built in code so that `linea demo` needs no input file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sweep_spec.h"

namespace linea_cli {

struct DemoCrease {
  int32_t v0 = 0;
  int32_t v1 = 0;
  double sharpness = 0.0;
};

// A sweep feature the demo inserts: one parameter set at one or more selections
// (several make a pattern, the prototype's "Create pattern"), each selection a
// directrix in the model's own vertex indices, as built here.
struct DemoFeature {
  std::string name;  // file stem suffix: <model>_<name>.obj
  SweepSpec spec;    // its directrix is left empty: each selection fills it
  std::vector<std::vector<int32_t>> selections;
};

// A control mesh in the arrays linea_surface_create() takes, plus its creases
// and the features the demo inserts into it, in order.
struct DemoModel {
  std::string name;               // file stem of the outputs
  std::string description;        // one line for the console and the report
  std::vector<double> positions;  // 3 per vertex
  std::vector<int32_t> face_sizes;
  std::vector<int32_t> face_vertices;
  std::vector<DemoCrease> creases;
  std::vector<DemoFeature> features;
};

// A vase of revolution: 10 profile points revolved in 16 segments, open at the
// top, closed at the bottom by a fan of quads around a valence-8 pole. Features:
// a rib around the belly, then a pattern of four cavities on the shoulder.
DemoModel make_vase_model();

// A gently curved car-door-like panel: an open 8 × 6 quad grid with a
// semi-sharp character line across it. Feature: a handle groove whose depth
// grows to a maximum in its middle and fades again (a mixed scale).
DemoModel make_door_panel_model();

// Every model the demo runs, in order.
std::vector<DemoModel> demo_models();

}  // namespace linea_cli
