// libFuzzer target: the `linea` command's argument parsing (every subcommand registered, nothing run).
//
// The input is the argument list, one argument per line. The commands are
// registered exactly as src/cli/main.cpp does (keep the two lists alike), and app.parse() runs with
// the fake argv; the command bodies (which read and write files) are never
// called. CLI11's usage errors are the expected answers; any other
// exception escaping the parse is a finding.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "command.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args{"linea"};
  std::string current;
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) args.push_back(current);
  if (args.size() > 64) return 0;  // CLI11 does not limit argv; neither does a shell
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  CLI::App app{"Linea", "linea"};
  app.set_version_flag("--version", std::string("0"), "Print the Linea version");
  app.require_subcommand(1);
  const std::vector<linea_cli::Command> commands{
      linea_cli::register_info_command(app),    linea_cli::register_refine_command(app),
      linea_cli::register_sweep_command(app),   linea_cli::register_render_command(app),
      linea_cli::register_demo_command(app),    linea_cli::register_bspline_command(app),
      linea_cli::register_charline_command(app), linea_cli::register_apply_command(app),
      linea_cli::register_edit_command(app),    linea_cli::register_history_command(app)};
  try {
    app.parse(static_cast<int>(args.size()), argv.data());
  } catch (const CLI::Success&) {
  } catch (const CLI::ParseError&) {
  }
  // Exactly one command is parsed after a successful parse (require_subcommand(1)).
  return 0;
}
