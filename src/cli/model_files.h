// Model files in the CLI: opening a mesh or a model, and reading a surface's history for printing.
#pragma once

#include <linea/linea.h>

#include <ostream>
#include <string>
#include <vector>

#include "surface_handle.h"
#include "sweep_insertion.h"

namespace linea_cli {

// A model file is recognised by its .json extension; anything else is a mesh file.
bool is_model_path(const std::string& path);

// Loads a mesh file or a model file (regenerating its history); errors name @p path.
SurfaceHandle open_surface(const std::string& path);

// Writes the model file of @p surface; errors name @p path.
void save_model(linea_surface surface, const std::string& path);

// One history entry as the CLI shows it.
struct HistoryLine {
  linea_feature_info info{};
  std::vector<int32_t> vertices;  // indices before the entry (-1: gone)
  std::vector<SweepDiagnostic> diagnostics;
};

std::vector<HistoryLine> read_history(linea_surface surface);

// Every item of a diagnostics list (the list stays the caller's to release).
std::vector<SweepDiagnostic> diagnostics_of(linea_diagnostics list);

// "rib", "vertex move", "crease"; "active", "suppressed", "failed".
std::string entry_name(const linea_feature_info& info);
std::string state_name(linea_entry_state state);

// One line per entry ("0  rib  active  id 1  7 vertices from 40 ..."), diagnostics indented under it.
void print_history(std::ostream& out, const std::vector<HistoryLine>& lines);

// The entries that failed, each with its first diagnostic, on @p out ("linea: warning: ...").
void warn_failed(std::ostream& out, const std::vector<HistoryLine>& lines);

}  // namespace linea_cli
