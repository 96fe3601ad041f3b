// The B-spline model file: the base surface and the character-line history as JSON with a version field.
#include "core/bspline_model/model_file.h"

#include <fstream>

#include "core/bspline_model/charline_json.h"
#include "core/error.h"
#include "core/io/json_fields.h"
#include "core/io/model_document.h"

namespace linea::bspline_model {
namespace {

using io::Json;
using io::JsonFields;

const std::vector<std::string> kind_names = {"character_line", "control_point_move"};

Json point_json(const Vec3& p) { return Json::array({p[0], p[1], p[2]}); }

Json points_json(const std::vector<Vec3>& points) {
  Json out = Json::array();
  for (const Vec3& p : points) out.push_back(point_json(p));
  return out;
}

Json base_json(const bspline::BSplineSurface& s) {
  return Json{{"degree_u", s.degree_u()},
              {"degree_v", s.degree_v()},
              {"knots_u", s.knots_u().knots()},
              {"knots_v", s.knots_v().knots()},
              {"control_points", points_json(s.control_points())},
              {"weights", s.weights()}};
}

Json entry_json(const Entry& e) {
  Json out{{"id", e.id},
           {"kind", e.kind == EntryKind::character_line ? kind_names[0] : kind_names[1]},
           {"suppressed", e.suppressed}};
  if (e.kind == EntryKind::control_point_move) {
    out["control_point"] = Json::array({e.i, e.j});
    // Only a move whose (i, j) never named a point has none (a hand-edited file).
    if (!e.window_u.empty() && !e.window_v.empty()) {
      out["window_u"] = e.window_u;
      out["window_v"] = e.window_v;
    }
    out["position"] = point_json(e.position);
    return out;
  }
  add_charline_fields(out, e.params);
  return out;
}

std::shared_ptr<const bspline::BSplineSurface> read_base(const JsonFields& r, const Json& doc) {
  const Json& base = r.member(doc, "base", "");
  const int32_t degree_u = r.integer(base, "degree_u", "base");
  const int32_t degree_v = r.integer(base, "degree_v", "base");
  std::vector<double> knots_u = r.numbers(base, "knots_u", "base");
  std::vector<double> knots_v = r.numbers(base, "knots_v", "base");
  const auto points = r.points(r.array(base, "control_points", "base"), "base.control_points");
  std::vector<double> weights = r.numbers(base, "weights", "base");
  try {
    return std::make_shared<const bspline::BSplineSurface>(
        degree_u, degree_v, std::move(knots_u), std::move(knots_v),
        std::vector<Vec3>(points.begin(), points.end()), std::move(weights));
  } catch (const Error& error) {
    // The surface names its own parameters ("knots_u: ..."); the file's are under base.
    r.fail("base", error.what());
  }
}

// A move's knot window along one direction: as many knots as the degree, not decreasing.
std::vector<double> read_window(const JsonFields& r, const Json& e, const std::string& key, const std::string& path,
                                int degree, const char* direction) {
  const std::string field = path + "." + key;
  std::vector<double> window = r.numbers(e, key, path);
  if (window.size() != static_cast<std::size_t>(degree))
    r.fail(field, "has " + std::to_string(window.size()) + " knots; a control point's window along " + direction +
                      " has degree_" + direction + " = " + std::to_string(degree));
  for (std::size_t k = 1; k < window.size(); ++k)
    if (window[k] < window[k - 1]) r.fail(JsonFields::index(field, k), "is smaller than the knot before it");
  return window;
}

Entry read_entry(const JsonFields& r, const Json& e, const std::string& path, const bspline::BSplineSurface& base) {
  Entry entry;
  entry.id = r.integer(e, "id", path);
  if (entry.id < 1) r.fail(path + ".id", "entry ids start at 1");
  entry.kind = r.choice(e, "kind", path, kind_names) == 0 ? EntryKind::character_line : EntryKind::control_point_move;
  entry.suppressed = r.boolean(e, "suppressed", path);
  if (entry.kind == EntryKind::character_line) {
    entry.params = read_charline_fields(r, e, path);
    return entry;
  }
  const Json& index = r.member(e, "control_point", path);
  const std::string field = path + ".control_point";
  if (!index.is_array() || index.size() != 2) r.fail(field, "expected [i, j]");
  entry.i = r.integer(index[0], field + "[0]");
  entry.j = r.integer(index[1], field + "[1]");
  if (entry.i < 0) r.fail(field + "[0]", "must not be negative");
  if (entry.j < 0) r.fail(field + "[1]", "must not be negative");
  // Files written before the windows were kept have neither: the move then
  // takes those of (i, j) on the net before it when the model is rebuilt.
  const bool has_u = e.contains("window_u"), has_v = e.contains("window_v");
  if (has_u != has_v) r.fail(path + (has_u ? ".window_v" : ".window_u"), "missing (a move has both windows or neither)");
  if (has_u) {
    entry.window_u = read_window(r, e, "window_u", path, base.degree_u(), "u");
    entry.window_v = read_window(r, e, "window_v", path, base.degree_v(), "v");
  }
  entry.position = r.point(r.member(e, "position", path), path + ".position");
  return entry;
}

}  // namespace

std::string model_to_text(const BSplineModel& model, const bspline::BSplineSurface& current) {
  const bspline::BSplineSurface& base = model.recording() ? *model.base() : current;
  return io::model_text(model_file_format, model_file_version, {{"base", base_json(base)}}, model.next_id(),
                        model.size(), [&](std::size_t i) { return entry_json(model.entry(i)); });
}

void save_model(const BSplineModel& model, const bspline::BSplineSurface& current, const std::string& path) {
  io::write_model_text(path, model_to_text(model, current));
}

LoadedModel parse_model(const std::string& text, const std::string& source) {
  const Json doc = io::parse_model_document(text, source, model_file_format, model_file_version);
  const JsonFields r(source);
  std::shared_ptr<const bspline::BSplineSurface> base = read_base(r, doc);
  const int32_t next_id = r.integer(doc, "next_id", "");
  if (next_id < 1) r.fail("next_id", "must be at least 1");
  std::vector<Entry> entries = io::read_entries<Entry>(
      r, doc, next_id, [&](const JsonFields& fields, const Json& e, const std::string& path) {
        return read_entry(fields, e, path, *base);
      });
  LoadedModel loaded;
  loaded.model = BSplineModel::rebuild(std::move(base), std::move(entries), next_id, loaded.surface);
  return loaded;
}

LoadedModel load_model(const std::string& path) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) throw Error(Status::io_error, path + ": cannot open for reading");
  // Read into a string sized up front: a stream copy (`text << file.rdbuf()`)
  // would swallow a failed allocation and hand a truncated file to the parser.
  const std::streamoff size = file.tellg();
  if (size < 0) throw Error(Status::io_error, path + ": cannot read");
  std::string text(static_cast<std::size_t>(size), '\0');
  file.seekg(0);
  if (!file.read(text.data(), size)) throw Error(Status::io_error, path + ": cannot read");
  return parse_model(text, path);
}

}  // namespace linea::bspline_model
