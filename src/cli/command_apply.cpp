// `linea apply MODEL -o OUT [--refine N]`: regenerates a saved model and writes the surface.
#include <linea/linea.h>

#include <iostream>
#include <memory>
#include <string>

#include "bspline_history.h"
#include "command.h"
#include "model_kind.h"
#include "model_files.h"
#include "option_checks.h"
#include "surface_queries.h"

namespace linea_cli {
namespace {

struct ApplyOptions {
  std::string model;
  std::string output;
  int32_t refine = 0;
  std::string obj;       // B-spline models: also a tessellation
  int32_t tessellate = 32;
  std::string iges;      // B-spline models: also IGES
};

// A B-spline model: the regenerated surface as .bspline (and a tessellation, IGES).
int run_bspline_apply(const ApplyOptions& o) {
  BSplineHandle surface;
  open_bspline_model(o.model, surface);
  const std::vector<HistoryLine> lines = read_bspline_history(surface.get());
  std::size_t active = 0;
  for (const HistoryLine& line : lines) active += line.info.state == LINEA_ENTRY_ACTIVE ? 1 : 0;
  std::cout << o.model << ": " << active << " of " << lines.size() << " entries applied; "
            << net_text(surface.get()) << '\n';
  warn_failed(std::cerr, lines);
  if (o.refine != 0) throw LineaError(LINEA_ERROR_INVALID_ARGUMENT, "--refine: a B-spline model has no refinement levels");
  const std::string ext = o.output.size() >= 8 ? o.output.substr(o.output.size() - 8) : "";
  if (ext != ".bspline")
    throw LineaError(LINEA_ERROR_INVALID_ARGUMENT, "--output: a B-spline model is written as .bspline ('" +
                                                       o.output + "' is not)");
  check(linea_bspline_write_file(surface.get(), o.output.c_str(), 2), o.output);
  std::cout << "wrote " << o.output << '\n';
  if (!o.obj.empty()) {
    check(linea_bspline_write_file(surface.get(), o.obj.c_str(), o.tessellate), o.obj);
    std::cout << "wrote " << o.obj << '\n';
  }
  if (!o.iges.empty()) {
    check(linea_bspline_write_file(surface.get(), o.iges.c_str(), 2), o.iges);
    std::cout << "wrote " << o.iges << '\n';
  }
  return 0;
}

int run_apply(const ApplyOptions& o) {
  if (model_kind(o.model) == ModelKind::bspline) return run_bspline_apply(o);
  if (!o.obj.empty() || !o.iges.empty())
    throw LineaError(LINEA_ERROR_INVALID_ARGUMENT, "--obj/--iges: for B-spline models only (write a surface with -o)");
  const SurfaceHandle surface = open_surface(o.model);
  const std::vector<HistoryLine> lines = read_history(surface.get());
  std::size_t active = 0;
  for (const HistoryLine& line : lines) active += line.info.state == LINEA_ENTRY_ACTIVE ? 1 : 0;
  const LevelCounts control = level_counts(surface.get(), 0);
  std::cout << o.model << ": " << active << " of " << lines.size() << " entries applied; control mesh "
            << control.vertices << " vertices, " << control.faces << " faces\n";
  warn_failed(std::cerr, lines);
  check(linea_surface_refine(surface.get(), o.refine), "--refine");
  if (o.refine > 0) {
    const LevelCounts refined = level_counts(surface.get(), o.refine);
    std::cout << "level " << o.refine << ": " << refined.vertices << " vertices, " << refined.faces << " faces\n";
  }
  check(linea_surface_write_file(surface.get(), o.output.c_str(), o.refine), o.output);
  std::cout << "wrote " << o.output << '\n';
  return 0;
}

}  // namespace

Command register_apply_command(CLI::App& parent) {
  auto o = std::make_shared<ApplyOptions>();
  CLI::App* app = parent.add_subcommand("apply", "Regenerate a model file and write its surface");
  app->add_option("MODEL", o->model, "Model file (.json)")->required();
  app->add_option("-o,--output", o->output,
                  "Output mesh: .obj .ply .off or .stl (a B-spline model: .bspline)")
      ->required();
  app->add_option("--obj", o->obj, "B-spline models: also write a tessellation (.obj)");
  app->add_option("--tessellate", o->tessellate, "B-spline models: samples per direction of the tessellation")
      ->check(CLI::Range(2, 4096))
      ->capture_default_str();
  app->add_option("--iges", o->iges, "B-spline models: also write IGES (.igs)");
  app->add_option("--refine", o->refine, "Refinement level of the output (0 = the control mesh)")
      ->check(non_negative_integer())
      ->capture_default_str();
  return Command{app, [o] { return run_apply(*o); }};
}

}  // namespace linea_cli
