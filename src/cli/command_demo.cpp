// `linea demo [--out DIR]`: runs the demo steps on the embedded models and patches, writes report.json.
#include <linea/linea.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "command.h"
#include "demo_models.h"
#include "demo_steps.h"
#include "json_file.h"

namespace linea_cli {

namespace {

struct DemoOptions {
  std::string out_dir = "linea-demo";
};

int run_demo(const DemoOptions& options) {
  const std::filesystem::path out_dir(options.out_dir);
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error)
    throw std::runtime_error(out_dir.string() + ": cannot create the directory (" +
                             error.message() + ")");

  nlohmann::ordered_json report = {{"linea_version", linea_version()},
                                   {"models", nlohmann::ordered_json::array()}};
  for (const DemoModel& model : demo_models()) {
    DemoContext context{model, out_dir, std::cout};
    for (const DemoStep& step : demo_steps()) {
      try {
        step.run(context);
      } catch (const std::exception& e) {
        // Say which step of which model failed: the library message alone cannot.
        throw std::runtime_error(model.name + ", " + step.name + ": " + e.what());
      }
    }
    report["models"].push_back(std::move(context.entry));
  }
  report["patches"] = nlohmann::ordered_json::array();
  for (const DemoPatch& patch : demo_patches()) {
    try {
      report["patches"].push_back(apply_demo_character_line(patch, out_dir, std::cout));
    } catch (const std::exception& e) {
      throw std::runtime_error(patch.name + ", character line: " + e.what());
    }
  }

  const std::filesystem::path report_path = out_dir / "report.json";
  write_json_file(report_path, report);
  std::cout << "wrote " << report_path.string() << '\n';
  return 0;
}

}  // namespace

Command register_demo_command(CLI::App& parent) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* app = parent.add_subcommand(
      "demo", "Run Linea on embedded default models and write meshes and report.json");
  app->add_option("--out", options->out_dir, "Output directory")->capture_default_str();
  return Command{app, [options] { return run_demo(*options); }};
}

}  // namespace linea_cli
