// Reading and printing the character-line history of a B-spline model file, through the C API.
#include "bspline_history.h"

#include <cstring>

namespace linea_cli {

void open_bspline_model(const std::string& path, BSplineHandle& out) {
  check(linea_bspline_create_from_model(path.c_str(), out.out()), path);
}

std::vector<HistoryLine> read_bspline_history(linea_bspline surface) {
  std::size_t count = 0;
  check(linea_bspline_feature_count(surface, &count));
  std::vector<HistoryLine> lines(count);
  for (std::size_t i = 0; i < count; ++i) {
    HistoryLine& line = lines[i];
    std::memset(&line.info, 0, sizeof(line.info));
    line.info.struct_size = sizeof(line.info);
    check(linea_bspline_feature_info(surface, i, &line.info));
    if (line.info.kind == LINEA_HISTORY_VERTEX_MOVE) {
      line.vertices.assign(2, 0);
      check(linea_bspline_feature_control_point(surface, i, &line.vertices[0], &line.vertices[1]));
    }
    linea_diagnostics list = nullptr;
    check(linea_bspline_feature_diagnostics(surface, i, &list));
    line.diagnostics = diagnostics_of(list);
    linea_diagnostics_release(list);
  }
  return lines;
}

void print_bspline_history(std::ostream& out, linea_bspline surface, const std::vector<HistoryLine>& lines) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const HistoryLine& line = lines[i];
    const linea_feature_info& info = line.info;
    const bool charline = info.kind == LINEA_HISTORY_CHARACTER_LINE;
    out << i << "  " << (charline ? "character line" : "control-point move") << "  " << state_name(info.state)
        << "  id " << info.id;
    if (charline) {
      linea_charline_params p;
      check(linea_bspline_feature_params(surface, i, &p));
      out << "  " << 1 + p.extra_target_count << (p.extra_target_count == 0 ? " target, " : " targets, ")
          << 1 + p.extra_limiting_count << (p.extra_limiting_count == 0 ? " limiting line" : " limiting lines");
      if (info.added_vertex_count > 0) out << "  (+" << info.added_vertex_count << " control points)";
    } else {
      out << "  control point (" << line.vertices[0] << ", " << line.vertices[1] << ") to (" << info.position[0]
          << ", " << info.position[1] << ", " << info.position[2] << ")";
    }
    out << '\n';
    for (const SweepDiagnostic& d : line.diagnostics) out << "     " << d.parameter << ": " << d.message << "\n";
  }
}

std::string net_text(linea_bspline surface) {
  int32_t du = 0, dv = 0, nu = 0, nv = 0;
  check(linea_bspline_get_counts(surface, &du, &dv, &nu, &nv));
  return "control net " + std::to_string(nu) + " x " + std::to_string(nv);
}

}  // namespace linea_cli
