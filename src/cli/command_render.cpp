// `linea render FILE -o PICTURE.png`: a headless picture of a mesh file's limit surface or of a
// B-spline surface file, with an optional curvature, light-line or deviation map.
#include <linea/linea.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bspline_handle.h"
#include "command.h"
#include "option_checks.h"
#include "surface_handle.h"

namespace linea_cli {

namespace {

struct RenderCliOptions {
  std::string input;
  std::string output;
  std::string map = "none";
  double range = 0.0;
  bool stripes = false;
  int32_t levels = 3;
  std::string camera;  // "px,py,pz;tx,ty,tz"
  std::string size = "800x600";
  bool wireframe = false;
  std::string light;        // "x,y,z": light direction B
  std::string light_point;  // "x,y,z": a point A of the light line
  std::string reference;  // --map deviation: the mesh file measured against
  int32_t lines = 0;
  int32_t samples = 64;   // B-spline grid samples per direction
};

// B-spline files are told from meshes by their extension.
bool is_bspline_file(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find_first_of("/\\", dot) != std::string::npos) return false;
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".bspline";
}

const std::map<std::string, linea_field>& field_names() {
  static const std::map<std::string, linea_field> names{{"none", LINEA_FIELD_NONE},
                                                        {"gaussian", LINEA_FIELD_GAUSSIAN},
                                                        {"mean", LINEA_FIELD_MEAN},
                                                        {"isophote", LINEA_FIELD_ISOPHOTE},
                                                        {"reflection", LINEA_FIELD_REFLECTION},
                                                        {"highlight", LINEA_FIELD_HIGHLIGHT},
                                                        {"silhouette", LINEA_FIELD_SILHOUETTE},
                                                        {"deviation", LINEA_FIELD_DEVIATION}};
  return names;
}

std::vector<std::string> field_choices() {
  std::vector<std::string> choices;
  for (const auto& entry : field_names()) choices.push_back(entry.first);
  return choices;
}

// Parses "a,b,c" into three finite numbers; false on anything else.
bool parse_triple(const std::string& text, std::array<double, 3>& out) {
  std::istringstream in(text);
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(in >> out[i]) || !std::isfinite(out[i])) return false;
    if (i < 2) {
      char comma = 0;
      if (!(in >> comma) || comma != ',') return false;
    }
  }
  in >> std::ws;
  return in.eof();
}

// "px,py,pz;tx,ty,tz" into the eye position and the point looked at.
bool parse_camera(const std::string& text, std::array<double, 3>& position,
                  std::array<double, 3>& target) {
  const std::size_t semicolon = text.find(';');
  if (semicolon == std::string::npos) return false;
  return parse_triple(text.substr(0, semicolon), position) &&
         parse_triple(text.substr(semicolon + 1), target);
}

// "WxH" into two whole numbers in 1..8192.
bool parse_size(const std::string& text, int32_t& width, int32_t& height) {
  std::istringstream in(text);
  long w = 0, h = 0;
  char x = 0;
  if (!(in >> w) || !(in >> x) || (x != 'x' && x != 'X') || !(in >> h)) return false;
  in >> std::ws;
  if (!in.eof() || w < 1 || w > 8192 || h < 1 || h > 8192) return false;
  width = static_cast<int32_t>(w);
  height = static_cast<int32_t>(h);
  return true;
}

int run_render(const RenderCliOptions& options) {
  linea_render_options render{};
  check(linea_render_options_init(&render));
  // The validators already checked these, so the parses and lookups cannot fail.
  parse_size(options.size, render.width, render.height);
  render.level = options.levels;
  render.field = field_names().at(options.map);
  if (options.stripes && render.field == LINEA_FIELD_NONE) render.field = LINEA_FIELD_ISOPHOTE;
  render.stripes = options.stripes ? 1 : 0;
  render.range = options.range;
  render.wireframe = options.wireframe ? 1 : 0;
  render.lines = options.lines;
  std::array<double, 3> triple{};
  if (!options.light.empty() && parse_triple(options.light, triple))
    for (std::size_t i = 0; i < 3; ++i) render.light_direction[i] = triple[i];
  if (!options.light_point.empty() && parse_triple(options.light_point, triple))
    for (std::size_t i = 0; i < 3; ++i) render.light_point[i] = triple[i];
  if (!options.camera.empty()) {
    std::array<double, 3> position{}, target{};
    parse_camera(options.camera, position, target);
    for (std::size_t i = 0; i < 3; ++i) {
      render.camera_position[i] = position[i];
      render.camera_target[i] = target[i];
    }
    render.auto_frame = 0;  // the camera is exactly where the user put it
  }
  if (is_bspline_file(options.input)) {
    BSplineHandle surface;
    check(linea_bspline_create_from_file(options.input.c_str(), surface.out()), options.input);
    check(linea_bspline_render_png(surface.get(), &render, options.samples, options.output.c_str()),
          options.output);
  } else {
    const SurfaceHandle surface = SurfaceHandle::from_file(options.input, nullptr);
    check(linea_surface_refine(surface.get(), options.levels), "--levels");
    SurfaceHandle reference;
    if (render.field == LINEA_FIELD_DEVIATION) {
      reference = SurfaceHandle::from_file(options.reference, nullptr);
      check(linea_surface_refine(reference.get(), options.levels), "--levels");
      render.reference = reference.get();
      render.reference_level = options.levels;
    }
    check(linea_surface_render_png(surface.get(), &render, options.output.c_str()), options.output);
  }
  std::cout << "wrote " << options.output << '\n';
  return 0;
}

}  // namespace

Command register_render_command(CLI::App& parent) {
  auto options = std::make_shared<RenderCliOptions>();
  CLI::App* app = parent.add_subcommand(
      "render",
      "Render a mesh file's limit surface or a B-spline surface to a PNG, optionally with a "
      "curvature, light-line or deviation map");
  app->add_option("FILE", options->input, "Input mesh (.obj .ply .off) or B-spline surface (.bspline)")
      ->required();
  app->add_option("-o,--output", options->output, "Output picture (.png)")->required();
  app->add_option("--map", options->map, "Field drawn on the surface")
      ->transform(one_of(field_choices()))
      ->capture_default_str();
  app->add_option("--range", options->range,
                  "Symmetric range of the colour map (<= 0: the largest |value|)")
      ->capture_default_str();
  app->add_flag("--stripes", options->stripes,
                "Black and white bands instead of colours (isophote stripes by default)");
  app->add_option("-l,--levels", options->levels, "Refinement levels before drawing")
      ->check(non_negative_integer())
      ->capture_default_str();
  app->add_option("--camera", options->camera,
                  "Eye and target as \"px,py,pz;tx,ty,tz\" (default: framed automatically)")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            std::array<double, 3> p{}, t{};
            return parse_camera(value, p, t)
                       ? std::string()
                       : "'" + value + "' is not \"px,py,pz;tx,ty,tz\" (six finite numbers)";
          },
          "EYE;TARGET"));
  app->add_option("--size", options->size, "Picture size WxH, each 1..8192")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            int32_t w = 0, h = 0;
            return parse_size(value, w, h) ? std::string()
                                           : "'" + value + "' is not WxH with W, H in 1..8192";
          },
          "WxH"))
      ->capture_default_str();
  app->add_flag("--wireframe", options->wireframe, "Draw the control mesh over the surface");
  const CLI::Validator triple_check(
      [](std::string& value) -> std::string {
        std::array<double, 3> t{};
        return parse_triple(value, t) ? std::string()
                                      : "'" + value + "' is not \"x,y,z\" (three finite numbers)";
      },
      "X,Y,Z");
  app->add_option("--light", options->light,
                  "Light direction B of isophotes and of the light line A + tB (default 0,0,1)")
      ->check(triple_check);
  app->add_option("--light-point", options->light_point,
                  "A point A of the light line of reflection and highlight lines (default 0,0,0)")
      ->check(triple_check);
  app->add_option("--reference", options->reference,
                  "--map deviation: the mesh file measured against (refined like FILE)");
  app->add_option("--lines", options->lines,
                  "Light lines drawn over the map: level sets of the field at N values evenly "
                  "spaced over (-range, range); 1 draws the zero level")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  app->add_option("--samples", options->samples,
                  "B-spline surfaces: grid samples per parameter direction")
      ->check(CLI::Range(2, 4096))
      ->capture_default_str();
  // Checked while parsing, so that a missing reference is a usage error.
  app->callback([options] {
    if (options->map == "deviation" && options->reference.empty())
      throw CLI::ValidationError("--reference",
                                 "--map deviation needs the mesh file to measure against");
    if (options->map != "deviation" && !options->reference.empty())
      throw CLI::ValidationError("--reference", "is read only with --map deviation");
  });
  return Command{app, [options] { return run_render(*options); }};
}

}  // namespace linea_cli
