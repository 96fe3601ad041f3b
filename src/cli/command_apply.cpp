// `linea apply MODEL -o OUT [--refine N]`: regenerates a saved model and writes the surface.
#include <linea/linea.h>

#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "model_files.h"
#include "option_checks.h"
#include "surface_queries.h"

namespace linea_cli {
namespace {

struct ApplyOptions {
  std::string model;
  std::string output;
  int32_t refine = 0;
};

int run_apply(const ApplyOptions& o) {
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
  app->add_option("-o,--output", o->output, "Output mesh: .obj .ply .off or .stl")->required();
  app->add_option("--refine", o->refine, "Refinement level of the output (0 = the control mesh)")
      ->check(non_negative_integer())
      ->capture_default_str();
  return Command{app, [o] { return run_apply(*o); }};
}

}  // namespace linea_cli
