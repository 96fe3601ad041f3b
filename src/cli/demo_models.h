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
// directrix in the model's own vertex indices, as built here. A boss or pocket has
// no selection: its outline (the closed section) and its curve are in the spec.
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
// a rib around the belly, a pattern of four cavities on the shoulder, then a boss
// between two of the cavities.
DemoModel make_vase_model();

// A gently curved car-door-like panel: an open 8 × 6 quad grid with a
// semi-sharp character line across it. Feature: a handle groove whose depth
// grows to a maximum in its middle and fades again (a mixed scale).
DemoModel make_door_panel_model();

// Every model the demo runs, in order.
std::vector<DemoModel> demo_models();

// A B-spline patch with the character line the demo applies to it: the arrays
// linea_bspline_create() and linea_charline_params take (clamped uniform knots).
struct DemoPatch {
  std::string name;         // file stem of the outputs
  std::string description;  // one line for the console and the report
  int32_t degree = 3;       // in u and in v
  int32_t count_u = 0, count_v = 0;
  std::vector<double> control_points;  // 3 per point, point (i, j) at i * count_v + j
  std::vector<double> target;          // the character line, 3 per point
  std::vector<double> limiting;        // closed: the last point repeats the first
  int32_t target_points = 8;
  double adaptive_epsilon = 1e-4;  // the relative deviation the adaptive loop aims for
  bool knots_auto = true;          // insert knots when the area has too few control points
  int32_t tessellation = 48;       // samples per direction of the OBJ
};

// A door skin: a clamped cubic patch 1.2 wide and 0.9 high, bent into a cylinder
// of radius 1.5 about the x axis as `linea bspline make --bend 1.5` makes it; its
// character line runs across the door, 1 % of the size proud of the skin, inside
// an elliptic limiting line.
DemoPatch make_door_skin_patch();

// Every patch the demo applies a character line to, in order.
std::vector<DemoPatch> demo_patches();

}  // namespace linea_cli
