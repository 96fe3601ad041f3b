// linea_surface_info as aligned text lines and as JSON, for `linea info` and the demo.
#include "info_report.h"

#include <iomanip>
#include <string>
#include <utility>
#include <vector>

namespace linea_cli {

namespace {

// One table drives both forms, so the text and JSON reports cannot drift apart.
struct InfoField {
  const char* label;  // text form
  const char* key;    // JSON form
  long long value;
};

std::vector<InfoField> info_fields(const linea_surface_info& info) {
  auto count = [](std::size_t n) { return static_cast<long long>(n); };
  return {
      {"vertices", "vertex_count", count(info.vertex_count)},
      {"faces", "face_count", count(info.face_count)},
      {"edges", "edge_count", count(info.edge_count)},
      {"euler characteristic", "euler_characteristic", info.euler_characteristic},
      {"genus", "genus", info.genus},
      {"components", "component_count", count(info.component_count)},
      {"boundary edges", "boundary_edge_count", count(info.boundary_edge_count)},
      {"boundary loops", "boundary_loop_count", count(info.boundary_loop_count)},
      {"crease edges", "crease_edge_count", count(info.crease_edge_count)},
      {"corner vertices", "corner_vertex_count", count(info.corner_vertex_count)},
      {"extraordinary vertices", "extraordinary_vertex_count",
       count(info.extraordinary_vertex_count)},
      {"non-quad faces", "non_quad_face_count", count(info.non_quad_face_count)},
  };
}

}  // namespace

void print_info(std::ostream& out, const linea_surface_info& info) {
  for (const InfoField& field : info_fields(info)) {
    const std::string label = std::string(field.label) + ":";
    out << "  " << std::left << std::setw(24) << label << field.value << '\n';
  }
  if (info.genus < 0) out << "  (genus is -1: the mesh is not connected or not orientable)\n";
}

nlohmann::ordered_json info_to_json(const linea_surface_info& info) {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const InfoField& field : info_fields(info)) json[field.key] = field.value;
  json["refined_level"] = info.refined_level;
  return json;
}

}  // namespace linea_cli
