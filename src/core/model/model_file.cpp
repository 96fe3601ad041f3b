// The model file: the base mesh and the feature history as JSON with a version field (docs/feature-model.md).
#include "core/model/model_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/bspline_model/charline_json.h"
#include "core/error.h"
#include "core/io/json_fields.h"
#include "core/io/model_document.h"

namespace linea::model {
namespace {

using io::Json;
using io::JsonFields;

constexpr const char* format_name = "linea-model";

const char* scheme_name(mesh::Scheme s) {
  switch (s) {
    case mesh::Scheme::catmull_clark:
      return "catmull_clark";
    case mesh::Scheme::loop:
      return "loop";
    case mesh::Scheme::bilinear:
      return "bilinear";
  }
  return "catmull_clark";
}

const char* boundary_name(mesh::BoundaryInterpolation b) {
  switch (b) {
    case mesh::BoundaryInterpolation::none:
      return "none";
    case mesh::BoundaryInterpolation::edge_only:
      return "edge_only";
    case mesh::BoundaryInterpolation::edge_and_corner:
      return "edge_and_corner";
  }
  return "edge_and_corner";
}

const char* entry_kind_name(EntryKind k) {
  switch (k) {
    case EntryKind::sweep:
      return "sweep";
    case EntryKind::vertex_move:
      return "vertex_move";
    case EntryKind::crease:
      return "crease";
    case EntryKind::character_line:
      return "character_line";
  }
  return "sweep";
}

Json point_json(const std::array<double, 3>& p) { return Json::array({p[0], p[1], p[2]}); }

Json points_json(const std::vector<sweep::Vec3>& points) {
  Json out = Json::array();
  for (const auto& p : points) out.push_back(point_json(p));
  return out;
}

Json id_json(VertexId id) { return Json::array({id.owner, id.local}); }

Json base_json(const subdiv::Surface& base) {
  const mesh::MeshData data = base.control_mesh().to_mesh_data();
  Json positions = Json::array(), faces = Json::array(), creases = Json::array(), corners = Json::array();
  for (std::size_t v = 0; v < data.vertex_count(); ++v)
    positions.push_back(Json::array({data.positions[3 * v], data.positions[3 * v + 1], data.positions[3 * v + 2]}));
  std::size_t offset = 0;
  for (int32_t size : data.face_sizes) {
    Json loop = Json::array();
    for (int32_t k = 0; k < size; ++k) loop.push_back(data.face_vertices[offset + static_cast<std::size_t>(k)]);
    offset += static_cast<std::size_t>(size);
    faces.push_back(std::move(loop));
  }
  // Creases come from a hash map: sorted, so that the same mesh gives the same bytes.
  std::vector<mesh::CreaseEdge> edges = data.creases;
  for (auto& e : edges)
    if (e.v0 > e.v1) std::swap(e.v0, e.v1);
  std::sort(edges.begin(), edges.end(), [](const auto& a, const auto& b) {
    return a.v0 != b.v0 ? a.v0 < b.v0 : a.v1 < b.v1;
  });
  for (const auto& e : edges) creases.push_back(Json::array({e.v0, e.v1, e.sharpness}));
  std::vector<mesh::CornerVertex> points = data.corners;
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.vertex < b.vertex; });
  for (const auto& c : points) corners.push_back(Json::array({c.vertex, c.sharpness}));
  std::vector<int32_t> holes = data.holes;
  std::sort(holes.begin(), holes.end());
  return Json{{"positions", std::move(positions)}, {"faces", std::move(faces)}, {"creases", std::move(creases)},
              {"corners", std::move(corners)}, {"holes", holes}};
}

Json entry_json(const Entry& e) {
  Json out{{"id", e.id}, {"kind", entry_kind_name(e.kind)}, {"suppressed", e.suppressed}};
  Json vertices = Json::array();
  for (VertexId id : e.vertices) vertices.push_back(id_json(id));
  switch (e.kind) {
    case EntryKind::sweep: {
      const sweep::FeatureParams& p = e.params;
      out["class"] = sweep::class_name(p.feature_class);
      out["section"] = {{"points", points_json(p.section.points)},
                        {"kind", p.section.kind == sweep::SectionKind::polyline ? "polyline" : "cubic_bspline"},
                        {"closed", p.section.closed}};
      out["directrix"] = {{"vertices", std::move(vertices)},
                          {"closed", p.directrix.closed},
                          {"curve", points_json(p.directrix.curve)},
                          {"snap_curve", points_json(p.directrix.snap_curve)},
                          {"snap_tolerance", p.directrix.snap_tolerance}};
      Json portions = Json::array();
      for (const auto& q : p.scaling.portions)
        portions.push_back({{"start", q.start},
                            {"law", q.law == sweep::PortionLaw::constant ? "constant" : "monotone"},
                            {"k0", q.k0},
                            {"k1", q.k1}});
      out["scaling"] = {{"behaviour", sweep::behaviour_name(p.scaling.behaviour)},
                        {"k", p.scaling.k},
                        {"k0", p.scaling.k0},
                        {"k1", p.scaling.k1},
                        {"portions", std::move(portions)},
                        {"alpha", p.scaling.alpha},
                        {"scale_width", p.scaling.scale_width},
                        {"scale_height", p.scaling.scale_height}};
      out["insertion_level"] = p.insertion_level;
      out["crease_sharpness"] = p.crease_sharpness;
      break;
    }
    case EntryKind::vertex_move:
      out["vertex"] = e.vertices.empty() ? Json::array() : id_json(e.vertices.front());
      out["position"] = point_json(e.position);
      break;
    case EntryKind::crease:
      out["vertices"] = std::move(vertices);
      out["sharpness"] = e.sharpness;
      break;
    case EntryKind::character_line:
      bspline_model::add_charline_fields(out, e.charline);  // the fields of a B-spline model's line
      break;
  }
  return out;
}

// A persistent vertex id [owner, local] (docs/feature-model.md), checked as the history can hold it.
VertexId read_vertex_id(const JsonFields& r, const Json& value, const std::string& field) {
  if (!value.is_array() || value.size() != 2) r.fail(field, "expected a vertex id [owner, local]");
  const VertexId id{r.integer(value[0], field + "[0]"), r.integer(value[1], field + "[1]")};
  if (id.owner < 0) r.fail(field + "[0]", "the owner must be 0 (the base) or an entry id");
  if (id.local < 0) r.fail(field + "[1]", "the local index must not be negative");
  return id;
}

std::shared_ptr<const subdiv::Surface> read_base(const JsonFields& r, const Json& doc, const std::string& source) {
  const Json& options = r.member(doc, "options", "");
  subdiv::SurfaceOptions o;
  o.scheme = static_cast<mesh::Scheme>(
      r.choice(options, "scheme", "options", {"catmull_clark", "loop", "bilinear"}));
  const int boundary = r.choice(options, "boundary", "options", {"none", "edge_only", "edge_and_corner"});
  o.boundary = static_cast<mesh::BoundaryInterpolation>(boundary);
  const Json& base = r.member(doc, "base", "");
  mesh::MeshData data;
  const Json& positions = r.array(base, "positions", "base");
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const auto p = r.point(positions[v], JsonFields::index("base.positions", v));
    data.positions.insert(data.positions.end(), p.begin(), p.end());
  }
  const Json& faces = r.array(base, "faces", "base");
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::string field = JsonFields::index("base.faces", f);
    if (!faces[f].is_array()) r.fail(field, "expected an array of vertex indices");
    data.face_sizes.push_back(static_cast<int32_t>(faces[f].size()));
    for (std::size_t k = 0; k < faces[f].size(); ++k)
      data.face_vertices.push_back(r.integer(faces[f][k], JsonFields::index(field, k)));
  }
  const Json& creases = r.array(base, "creases", "base");
  for (std::size_t i = 0; i < creases.size(); ++i) {
    const std::string field = JsonFields::index("base.creases", i);
    if (!creases[i].is_array() || creases[i].size() != 3) r.fail(field, "expected [v0, v1, sharpness]");
    data.creases.push_back({r.integer(creases[i][0], field + "[0]"), r.integer(creases[i][1], field + "[1]"),
                            r.number(creases[i][2], field + "[2]")});
  }
  const Json& corners = r.array(base, "corners", "base");
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const std::string field = JsonFields::index("base.corners", i);
    if (!corners[i].is_array() || corners[i].size() != 2) r.fail(field, "expected [vertex, sharpness]");
    data.corners.push_back({r.integer(corners[i][0], field + "[0]"), r.number(corners[i][1], field + "[1]")});
  }
  const Json& holes = r.array(base, "holes", "base");
  for (std::size_t i = 0; i < holes.size(); ++i)
    data.holes.push_back(r.integer(holes[i], JsonFields::index("base.holes", i)));
  try {
    return std::make_shared<const subdiv::Surface>(data, o);
  } catch (const Error& error) {
    throw Error(error.status(), source + ": base: " + error.what());
  }
}

sweep::FeatureParams read_sweep(const JsonFields& r, const Json& e, const std::string& path,
                                std::vector<VertexId>& vertices) {
  sweep::FeatureParams p;
  p.feature_class = static_cast<sweep::FeatureClass>(
      r.choice(e, "class", path, {"rib", "groove", "bump", "cavity", "boss", "pocket"}));
  const std::string section_path = JsonFields::join(path, "section");
  const Json& section = r.member(e, "section", path);
  p.section.points = r.points(section, "points", section_path);
  p.section.kind = r.choice(section, "kind", section_path, {"polyline", "cubic_bspline"}) == 0
                       ? sweep::SectionKind::polyline
                       : sweep::SectionKind::cubic_bspline;
  p.section.closed = r.boolean(section, "closed", section_path);
  const std::string directrix_path = JsonFields::join(path, "directrix");
  const Json& directrix = r.member(e, "directrix", path);
  const Json& ids = r.array(directrix, "vertices", directrix_path);
  for (std::size_t k = 0; k < ids.size(); ++k)
    vertices.push_back(read_vertex_id(r, ids[k], JsonFields::index(directrix_path + ".vertices", k)));
  p.directrix.closed = r.boolean(directrix, "closed", directrix_path);
  p.directrix.curve = r.points(directrix, "curve", directrix_path);
  p.directrix.snap_curve = r.points(directrix, "snap_curve", directrix_path);
  p.directrix.snap_tolerance = r.number(directrix, "snap_tolerance", directrix_path);
  const std::string scaling_path = JsonFields::join(path, "scaling");
  const Json& scaling = r.member(e, "scaling", path);
  p.scaling.behaviour = static_cast<sweep::Behaviour>(
      r.choice(scaling, "behaviour", scaling_path, {"constant", "monotone", "mixed"}));
  p.scaling.k = r.number(scaling, "k", scaling_path);
  p.scaling.k0 = r.number(scaling, "k0", scaling_path);
  p.scaling.k1 = r.number(scaling, "k1", scaling_path);
  const Json& portions = r.array(scaling, "portions", scaling_path);
  for (std::size_t i = 0; i < portions.size(); ++i) {
    const std::string portion_path = JsonFields::index(scaling_path + ".portions", i);
    sweep::Portion q;
    q.start = r.integer(portions[i], "start", portion_path);
    q.law = r.choice(portions[i], "law", portion_path, {"constant", "monotone"}) == 0 ? sweep::PortionLaw::constant
                                                                                      : sweep::PortionLaw::monotone;
    q.k0 = r.number(portions[i], "k0", portion_path);
    q.k1 = r.number(portions[i], "k1", portion_path);
    p.scaling.portions.push_back(q);
  }
  p.scaling.alpha = r.number(scaling, "alpha", scaling_path);
  p.scaling.scale_width = r.boolean(scaling, "scale_width", scaling_path);
  p.scaling.scale_height = r.boolean(scaling, "scale_height", scaling_path);
  p.insertion_level = r.integer(e, "insertion_level", path);
  p.crease_sharpness = r.number(e, "crease_sharpness", path);
  return p;
}

Entry read_entry(const JsonFields& r, const Json& e, const std::string& path) {
  Entry entry;
  entry.id = r.integer(e, "id", path);
  if (entry.id < 1) r.fail(path + ".id", "entry ids start at 1");
  entry.kind = static_cast<EntryKind>(r.choice(e, "kind", path, {"sweep", "vertex_move", "crease", "character_line"}));
  entry.suppressed = r.boolean(e, "suppressed", path);
  switch (entry.kind) {
    case EntryKind::sweep:
      entry.params = read_sweep(r, e, path, entry.vertices);
      break;
    case EntryKind::vertex_move:
      entry.vertices = {read_vertex_id(r, r.member(e, "vertex", path), path + ".vertex")};
      entry.position = r.point(r.member(e, "position", path), path + ".position");
      break;
    case EntryKind::crease: {
      const Json& ids = r.array(e, "vertices", path);
      if (ids.size() != 1 && ids.size() != 2) r.fail(path + ".vertices", "expected 1 (a corner) or 2 (an edge) vertex ids");
      for (std::size_t k = 0; k < ids.size(); ++k)
        entry.vertices.push_back(read_vertex_id(r, ids[k], JsonFields::index(path + ".vertices", k)));
      entry.sharpness = r.number(e, "sharpness", path);
      break;
    }
    case EntryKind::character_line:
      entry.charline = bspline_model::read_charline_fields(r, e, path);
      break;
  }
  return entry;
}

}  // namespace

std::string model_to_text(const FeatureModel& model, const subdiv::Surface& current) {
  const subdiv::Surface& base = model.recording() ? *model.base() : current;
  const Json options{{"scheme", scheme_name(base.options().scheme)},
                     {"boundary", boundary_name(base.options().boundary)}};
  return io::model_text(format_name, model_file_version, {{"options", options}, {"base", base_json(base)}},
                        model.next_id(), model.size(), [&](std::size_t i) { return entry_json(model.entry(i)); });
}

void save_model(const FeatureModel& model, const subdiv::Surface& current, const std::string& path) {
  io::write_model_text(path, model_to_text(model, current));
}

LoadedModel parse_model(const std::string& text, const std::string& source) {
  const Json doc = io::parse_model_document(text, source, format_name, model_file_version);
  const JsonFields r(source);
  std::shared_ptr<const subdiv::Surface> base = read_base(r, doc, source);
  const int32_t next_id = r.integer(doc, "next_id", "");
  std::vector<Entry> entries = io::read_entries<Entry>(r, doc, next_id, read_entry);
  LoadedModel loaded;
  loaded.model = FeatureModel::rebuild(std::move(base), std::move(entries), next_id, loaded.surface);
  return loaded;
}

LoadedModel load_model(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(Status::io_error, path + ": cannot open for reading");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw Error(Status::io_error, path + ": cannot read");
  return parse_model(text.str(), path);
}

}  // namespace linea::model
