// The history of a B-spline model file in the CLI: opening it, reading and printing its entries.
#pragma once

#include <linea/linea.h>

#include <ostream>
#include <string>
#include <vector>

#include "bspline_handle.h"
#include "model_files.h"

namespace linea_cli {

// Loads a B-spline model file (regenerating its history); errors name @p path.
void open_bspline_model(const std::string& path, BSplineHandle& out);

// Every entry: its info, for a control-point move {i, j} in `vertices`, its diagnostics.
std::vector<HistoryLine> read_bspline_history(linea_bspline surface);

// One line per entry ("0  character line  active  id 1  1 target, 1 limiting line ..."),
// diagnostics indented under it.
void print_bspline_history(std::ostream& out, linea_bspline surface, const std::vector<HistoryLine>& lines);

// "control net 13 x 13".
std::string net_text(linea_bspline surface);

}  // namespace linea_cli
