// Model files in the CLI: opening a mesh or a model, and reading a surface's history for printing.
#include "model_files.h"

#include <cstring>

#include "sweep_names.h"

namespace linea_cli {
namespace {

std::vector<SweepDiagnostic> entry_diagnostics(linea_surface surface, std::size_t index) {
  linea_diagnostics list = nullptr;
  check(linea_surface_feature_diagnostics(surface, index, &list));
  std::vector<SweepDiagnostic> out = diagnostics_of(list);
  linea_diagnostics_release(list);
  return out;
}

}  // namespace

bool is_model_path(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

SurfaceHandle open_surface(const std::string& path) {
  if (!is_model_path(path)) return SurfaceHandle::from_file(path, nullptr);
  linea_surface surface = nullptr;
  check(linea_surface_create_from_model(path.c_str(), &surface), path);
  return SurfaceHandle(surface);
}

void save_model(linea_surface surface, const std::string& path) {
  check(linea_surface_save_model(surface, path.c_str()), path);
}

std::vector<HistoryLine> read_history(linea_surface surface) {
  std::size_t count = 0;
  check(linea_surface_feature_count(surface, &count));
  std::vector<HistoryLine> lines(count);
  for (std::size_t i = 0; i < count; ++i) {
    HistoryLine& line = lines[i];
    std::memset(&line.info, 0, sizeof(line.info));
    line.info.struct_size = sizeof(line.info);
    check(linea_surface_feature_info(surface, i, &line.info));
    line.vertices.resize(line.info.vertex_count);
    if (!line.vertices.empty())
      check(linea_surface_feature_vertices(surface, i, line.vertices.data(), line.vertices.size()));
    line.diagnostics = entry_diagnostics(surface, i);
  }
  return lines;
}

std::vector<SweepDiagnostic> diagnostics_of(linea_diagnostics list) {
  std::vector<SweepDiagnostic> out;
  std::size_t count = 0;
  check(linea_diagnostics_count(list, &count));
  for (std::size_t k = 0; k < count; ++k) {
    int32_t code = 0;
    const char* parameter = nullptr;
    const char* message = nullptr;
    check(linea_diagnostics_get(list, k, &code, &parameter, &message));
    out.push_back({linea_diagnostic_code_name(code), parameter, message});
  }
  return out;
}

std::string entry_name(const linea_feature_info& info) {
  switch (info.kind) {
    case LINEA_HISTORY_SWEEP:
      return feature_class_name(info.feature_class);
    case LINEA_HISTORY_VERTEX_MOVE:
      return "vertex move";
    case LINEA_HISTORY_CREASE:
      return "crease";
    case LINEA_HISTORY_CHARACTER_LINE:
      return "character line";
  }
  return "entry";
}

std::string state_name(linea_entry_state state) {
  switch (state) {
    case LINEA_ENTRY_ACTIVE:
      return "active";
    case LINEA_ENTRY_SUPPRESSED:
      return "suppressed";
    case LINEA_ENTRY_FAILED:
      return "failed";
  }
  return "unknown";
}

void print_history(std::ostream& out, const std::vector<HistoryLine>& lines) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const HistoryLine& line = lines[i];
    const linea_feature_info& info = line.info;
    out << i << "  " << entry_name(info) << "  " << state_name(info.state) << "  id " << info.id;
    const std::string first = line.vertices.empty() ? "-" : std::to_string(line.vertices.front());
    switch (info.kind) {
      case LINEA_HISTORY_SWEEP:
        out << "  directrix of " << line.vertices.size() << " vertices from " << first;
        if (info.state == LINEA_ENTRY_ACTIVE)
          out << "  (+" << info.added_vertex_count << " -" << info.removed_vertex_count << " vertices)";
        break;
      case LINEA_HISTORY_VERTEX_MOVE:
        out << "  vertex " << first << " to (" << info.position[0] << ", " << info.position[1] << ", "
            << info.position[2] << ")";
        break;
      case LINEA_HISTORY_CREASE:
        out << "  " << (line.vertices.size() == 2 ? "edge " : "corner ") << first;
        if (line.vertices.size() == 2) out << "-" << line.vertices[1];
        out << " sharpness " << info.sharpness;
        break;
      case LINEA_HISTORY_CHARACTER_LINE:  // on a surface (B-spline models print with print_bspline_history)
        if (info.state == LINEA_ENTRY_ACTIVE) out << "  " << info.added_vertex_count << " control vertices moved";
        break;
    }
    out << '\n';
    for (const SweepDiagnostic& d : line.diagnostics)
      out << "     " << d.parameter << ": " << d.message << " [" << d.code << "]\n";
  }
}

void warn_failed(std::ostream& out, const std::vector<HistoryLine>& lines) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].info.state != LINEA_ENTRY_FAILED) continue;
    out << "linea: warning: feature " << i << " (" << entry_name(lines[i].info) << ") no longer fits and is skipped";
    if (!lines[i].diagnostics.empty())
      out << ": " << lines[i].diagnostics.front().parameter << ": " << lines[i].diagnostics.front().message;
    out << '\n';
  }
}

}  // namespace linea_cli
