// One sweep insertion through the C API: its diagnostics and topology edit read into plain vectors.
#include "sweep_insertion.h"

#include <algorithm>
#include <memory>

#include "surface_handle.h"

namespace linea_cli {

namespace {

struct DiagnosticsRelease {
  void operator()(linea_diagnostics_t* list) const { linea_diagnostics_release(list); }
};
struct EditRelease {
  void operator()(linea_edit_t* edit) const { linea_edit_release(edit); }
};
using DiagnosticsHandle = std::unique_ptr<linea_diagnostics_t, DiagnosticsRelease>;
using EditHandle = std::unique_ptr<linea_edit_t, EditRelease>;

std::vector<SweepDiagnostic> read_diagnostics(linea_diagnostics list) {
  std::size_t count = 0;
  check(linea_diagnostics_count(list, &count));
  std::vector<SweepDiagnostic> items;
  for (std::size_t i = 0; i < count; ++i) {
    int32_t code = 0;
    const char* parameter = nullptr;
    const char* message = nullptr;
    check(linea_diagnostics_get(list, i, &code, &parameter, &message));
    items.push_back(
        {linea_diagnostic_code_name(code), parameter ? parameter : "", message ? message : ""});
  }
  return items;
}

// The C calls want non-NULL buffers even when there is nothing to copy.
template <typename T>
std::vector<T> buffer(std::size_t count) {
  return std::vector<T>(std::max<std::size_t>(count, 1));
}

void read_edit(linea_edit edit, SweepOutcome& outcome) {
  linea_edit_summary& s = outcome.summary;
  s.struct_size = sizeof(s);
  check(linea_edit_get_summary(edit, &s));

  auto removed_vertices = buffer<int32_t>(s.removed_vertex_count);
  auto removed_faces = buffer<int32_t>(s.removed_face_count);
  check(linea_edit_removed(edit, removed_vertices.data(), removed_vertices.size(),
                           removed_faces.data(), removed_faces.size()));
  removed_vertices.resize(s.removed_vertex_count);
  removed_faces.resize(s.removed_face_count);

  auto added_vertices = buffer<int32_t>(s.added_vertex_count);
  auto added_positions = buffer<double>(3 * s.added_vertex_count);
  check(linea_edit_added_vertices(edit, added_vertices.data(), added_positions.data(),
                                  added_vertices.size()));
  added_vertices.resize(s.added_vertex_count);

  auto added_faces = buffer<int32_t>(s.added_face_count);
  auto added_sizes = buffer<int32_t>(s.added_face_count);
  auto added_loops = buffer<int32_t>(s.added_face_vertex_count);
  check(linea_edit_added_faces(edit, added_faces.data(), added_sizes.data(), added_faces.size(),
                               added_loops.data(), added_loops.size()));
  added_faces.resize(s.added_face_count);

  auto from = buffer<int32_t>(s.moved_vertex_count);
  auto to = buffer<int32_t>(s.moved_vertex_count);
  check(linea_edit_moved(edit, from.data(), to.data(), from.size(), nullptr, nullptr, 0));
  for (std::size_t i = 0; i < s.moved_vertex_count; ++i)
    outcome.moved_vertices.emplace_back(from[i], to[i]);

  outcome.removed_vertices = std::move(removed_vertices);
  outcome.removed_faces = std::move(removed_faces);
  outcome.added_vertices = std::move(added_vertices);
  outcome.added_faces = std::move(added_faces);
}

}  // namespace

int32_t SweepOutcome::map_vertex(int32_t before) const {
  if (std::binary_search(removed_vertices.begin(), removed_vertices.end(), before)) return -1;
  for (const auto& [from, to] : moved_vertices)
    if (from == before) return to;
  return before;
}

SweepOutcome insert_sweep(linea_surface surface, const SweepSpec& spec) {
  const linea_sweep_params params = spec.params();
  linea_edit edit = nullptr;
  linea_diagnostics diagnostics = nullptr;
  const linea_status status = linea_surface_insert_sweep(surface, &params, &edit, &diagnostics);
  // Owned at once, before any other Linea call, whatever the status.
  const EditHandle edit_owner(edit);
  const DiagnosticsHandle diagnostics_owner(diagnostics);

  SweepOutcome outcome;
  if (status != LINEA_OK) {
    const std::string message = linea_last_error_message();
    if (status == LINEA_ERROR_INVALID_ARGUMENT && diagnostics) {
      outcome.diagnostics = read_diagnostics(diagnostics);
      if (!outcome.diagnostics.empty()) return outcome;
    }
    throw LineaError(status, message.empty() ? linea_status_name(status) : message);
  }
  outcome.inserted = true;
  read_edit(edit, outcome);
  return outcome;
}

nlohmann::ordered_json diagnostics_to_json(const std::vector<SweepDiagnostic>& diagnostics) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const SweepDiagnostic& d : diagnostics)
    list.push_back({{"code", d.code}, {"parameter", d.parameter}, {"message", d.message}});
  return list;
}

void print_diagnostics(std::ostream& out, const std::vector<SweepDiagnostic>& diagnostics) {
  for (const SweepDiagnostic& d : diagnostics)
    out << "linea: invalid: " << d.parameter << ": " << d.message << " [" << d.code << "]\n";
}

}  // namespace linea_cli
