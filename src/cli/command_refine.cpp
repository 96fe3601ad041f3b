// `linea refine FILE -o OUT --levels N`: uniform refinement of a mesh file, written at level N.
#include <linea/linea.h>

#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "enum_names.h"
#include "option_checks.h"
#include "surface_handle.h"
#include "surface_queries.h"

namespace linea_cli {

namespace {

struct RefineOptions {
  std::string input;
  std::string output;
  int32_t levels = 0;  // checked >= 0 by the parser
  std::string scheme = "catmark";
  std::string boundary = "edge-and-corner";
};

void print_counts(std::ostream& out, const char* what, const LevelCounts& counts) {
  out << what << ": " << counts.vertices << " vertices, " << counts.faces << " faces\n";
}

int run_refine(const RefineOptions& options) {
  linea_surface_options surface_opts{};
  check(linea_surface_options_init(&surface_opts));
  // The validators already made these canonical, so the lookups cannot miss.
  surface_opts.scheme = scheme_names().at(options.scheme);
  surface_opts.boundary = boundary_names().at(options.boundary);

  const SurfaceHandle surface = SurfaceHandle::from_file(options.input, &surface_opts);
  print_counts(std::cout, "level 0", level_counts(surface.get(), 0));
  check(linea_surface_refine(surface.get(), options.levels), "--levels");
  if (options.levels > 0)
    print_counts(std::cout, ("level " + std::to_string(options.levels)).c_str(),
                 level_counts(surface.get(), options.levels));
  check(linea_surface_write_file(surface.get(), options.output.c_str(), options.levels),
        options.output);
  std::cout << "wrote " << options.output << '\n';
  return 0;
}

}  // namespace

Command register_refine_command(CLI::App& parent) {
  auto options = std::make_shared<RefineOptions>();
  CLI::App* app =
      parent.add_subcommand("refine", "Refine a mesh file uniformly and write the finest level");
  app->add_option("FILE", options->input, "Input mesh (.obj .ply .off)")->required();
  app->add_option("-o,--output", options->output, "Output mesh: .obj .ply .off or .stl")
      ->required();
  // Only the sign is checked here; the library owns the upper limit and says what it is.
  app->add_option("-l,--levels", options->levels, "Number of refinement levels")
      ->required()
      ->check(non_negative_integer());
  app->add_option("--scheme", options->scheme, "Subdivision scheme (file tags win)")
      ->transform(one_of(scheme_choices()))
      ->capture_default_str();
  app->add_option("--boundary", options->boundary, "Boundary interpolation (file tags win)")
      ->transform(one_of(boundary_choices()))
      ->capture_default_str();
  return Command{app, [options] { return run_refine(*options); }};
}

}  // namespace linea_cli
