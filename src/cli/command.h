// The shape of a subcommand: registered on the CLI11 app, run once parsing has succeeded.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace linea_cli {

// Parsing and running are separate so that every usage error is reported (exit 2)
// before any work starts, and runtime failures (exit 1) are told apart from them.
struct Command {
  CLI::App* app = nullptr;   // owned by the parent app
  std::function<int()> run;  // returns the exit status; may throw
};

Command register_info_command(CLI::App& parent);
Command register_refine_command(CLI::App& parent);
Command register_demo_command(CLI::App& parent);
Command register_sweep_command(CLI::App& parent);
Command register_render_command(CLI::App& parent);
Command register_bspline_command(CLI::App& parent);
Command register_charline_command(CLI::App& parent);
Command register_apply_command(CLI::App& parent);
Command register_edit_command(CLI::App& parent);
Command register_history_command(CLI::App& parent);

}  // namespace linea_cli
