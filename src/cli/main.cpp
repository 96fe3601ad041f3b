// The `linea` command: the CLI11 app, subcommand registration, and the mapping of errors to exit
// codes.
#include <linea/linea.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command.h"

namespace {

// Exit statuses: 0 success, 1 a runtime failure (bad file, library error), 2 a usage error.
constexpr int exit_runtime_error = 1;
constexpr int exit_usage_error = 2;

int report_error(const std::string& message, int status) {
  std::cerr << "linea: error: " << message << std::endl;
  return status;
}

// Without a command CLI11 only says "A subcommand is required", even when the real
// problem is a mistyped command or option; name the offending word instead.
std::string usage_message(const CLI::App& app, const CLI::ParseError& error) {
  if (!app.get_subcommands().empty()) return error.what();
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({}))
    names += (names.empty() ? "" : ", ") + sub->get_name();
  const std::vector<std::string> left = app.remaining();
  if (left.empty()) return "no command given (expected one of: " + names + ")";
  const std::string& word = left.front();
  if (!word.empty() && word[0] == '-') return "unknown option '" + word + "'";
  return "unknown command '" + word + "' (expected one of: " + names + ")";
}

}  // namespace

int main(int argc, char** argv) {
  // Everything that can throw, CLI11's setup included, stays inside the try blocks:
  // the user must see one line on stderr, never std::terminate.
  try {
    CLI::App app{"Linea: styling features on Catmull-Clark subdivision surfaces.", "linea"};
    app.set_version_flag("--version", std::string(linea_version()), "Print the Linea version");
    app.require_subcommand(1);
    const std::vector<linea_cli::Command> commands{
        linea_cli::register_info_command(app), linea_cli::register_refine_command(app),
        linea_cli::register_sweep_command(app), linea_cli::register_render_command(app),
        linea_cli::register_demo_command(app),
        linea_cli::register_bspline_command(app), linea_cli::register_charline_command(app),
        linea_cli::register_apply_command(app), linea_cli::register_edit_command(app),
        linea_cli::register_history_command(app)};
    // Set after the subcommands are added: CLI11 copies a parent's footer into new children.
    app.footer("Run 'linea COMMAND --help' for the options of one command.");
    try {
      app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help and --version
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      return report_error(usage_message(app, e), exit_usage_error);
    }

    for (const linea_cli::Command& command : commands)
      if (command.app->parsed()) return command.run();
    return report_error("no command given", exit_usage_error);
  } catch (const std::exception& e) {
    return report_error(e.what(), exit_runtime_error);
  } catch (...) {
    return report_error("unknown failure", exit_runtime_error);
  }
}
