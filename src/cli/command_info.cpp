// `linea info FILE [--json]`: the topological summary of a mesh file.
#include <linea/linea.h>

#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "enum_names.h"
#include "info_report.h"
#include "surface_handle.h"
#include "surface_queries.h"

namespace linea_cli {

namespace {

struct InfoOptions {
  std::string file;
  bool json = false;
};

int run_info(const InfoOptions& options) {
  const SurfaceHandle surface = SurfaceHandle::from_file(options.file, nullptr);
  const linea_surface_info info = surface_info(surface.get());
  const linea_surface_options surface_opts = surface_options(surface.get());
  if (options.json) {
    nlohmann::ordered_json json = {{"file", options.file},
                                   {"scheme", scheme_name(surface_opts.scheme)},
                                   {"boundary", boundary_name(surface_opts.boundary)}};
    json.update(info_to_json(info));
    std::cout << json.dump(2) << '\n';
  } else {
    std::cout << options.file << " (scheme " << scheme_name(surface_opts.scheme) << ", boundary "
              << boundary_name(surface_opts.boundary) << ")\n";
    print_info(std::cout, info);
  }
  return 0;
}

}  // namespace

Command register_info_command(CLI::App& parent) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* app =
      parent.add_subcommand("info", "Print counts and topology of a mesh file (.obj .ply .off)");
  app->add_option("FILE", options->file, "Mesh file to inspect")->required();
  app->add_flag("--json", options->json, "Print the summary as JSON");
  return Command{app, [options] { return run_info(*options); }};
}

}  // namespace linea_cli
