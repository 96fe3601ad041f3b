// `linea history MODEL`: the features of a model file in order, with their state and diagnostics.
#include <linea/linea.h>

#include <iostream>
#include <memory>
#include <string>

#include "bspline_history.h"
#include "command.h"
#include "model_kind.h"
#include "model_files.h"
#include "surface_queries.h"

namespace linea_cli {
namespace {

int run_bspline_history(const std::string& path) {
  BSplineHandle surface;
  open_bspline_model(path, surface);
  const std::vector<HistoryLine> lines = read_bspline_history(surface.get());
  std::cout << path << ": " << lines.size() << (lines.size() == 1 ? " entry" : " entries") << "; "
            << net_text(surface.get()) << "\n";
  print_bspline_history(std::cout, surface.get(), lines);
  return 0;
}

int run_history(const std::string& path) {
  if (model_kind(path) == ModelKind::bspline) return run_bspline_history(path);
  const SurfaceHandle surface = open_surface(path);
  const std::vector<HistoryLine> lines = read_history(surface.get());
  const LevelCounts counts = level_counts(surface.get(), 0);
  std::cout << path << ": " << lines.size() << (lines.size() == 1 ? " entry" : " entries") << "; control mesh "
            << counts.vertices << " vertices, " << counts.faces << " faces\n";
  print_history(std::cout, lines);
  return 0;
}

}  // namespace

Command register_history_command(CLI::App& parent) {
  auto path = std::make_shared<std::string>();
  CLI::App* app = parent.add_subcommand("history", "List the features of a model file with their state");
  app->add_option("MODEL", *path, "Model file (.json)")->required();
  return Command{app, [path] { return run_history(*path); }};
}

}  // namespace linea_cli
