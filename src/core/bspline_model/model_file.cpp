// The B-spline model file: the base surface and the character-line history as JSON with a version field.
#include "core/bspline_model/model_file.h"

#include <fstream>

#include "core/error.h"
#include "core/io/json_fields.h"
#include "core/io/model_document.h"

namespace linea::bspline_model {
namespace {

using io::Json;
using io::JsonFields;

const std::vector<std::string> law_names = {"uniform", "arclength", "curvature"};
const std::vector<std::string> tangency_names = {"none", "target", "limiting", "both"};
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
    out["position"] = point_json(e.position);
    return out;
  }
  const CharlineParams& p = e.params;
  Json targets = Json::array();
  for (const TargetSpec& t : p.targets)
    targets.push_back({{"points", points_json(t.points)}, {"initial", points_json(t.initial)}});
  Json limiting = Json::array();
  for (const auto& line : p.limiting) limiting.push_back(points_json(line));
  out["targets"] = std::move(targets);
  out["limiting"] = std::move(limiting);
  out["law"] = law_names[static_cast<std::size_t>(p.law)];
  out["target_points"] = p.target_points;
  out["limiting_points"] = p.limiting_points;
  out["tangency"] = tangency_names[static_cast<std::size_t>(p.tangency)];
  out["relaxation"] = p.relaxation;
  out["adaptive_epsilon"] = p.adaptive_epsilon;
  out["max_steps"] = p.max_steps;
  out["knots_auto"] = p.knots_auto;
  out["sliding"] = p.sliding;
  out["target_accuracy"] = p.target_accuracy;
  out["twist_start"] = p.twist_start;
  out["twist_end"] = p.twist_end;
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

CharlineParams read_charline(const JsonFields& r, const Json& e, const std::string& path) {
  CharlineParams p;
  const Json& targets = r.array(e, "targets", path);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const std::string t = JsonFields::index(path + ".targets", k);
    TargetSpec spec;
    spec.points = r.points(r.member(targets[k], "points", t), t + ".points");
    spec.initial = r.points(r.member(targets[k], "initial", t), t + ".initial");
    p.targets.push_back(std::move(spec));
  }
  const Json& limiting = r.array(e, "limiting", path);
  for (std::size_t k = 0; k < limiting.size(); ++k)
    p.limiting.push_back(r.points(limiting[k], JsonFields::index(path + ".limiting", k)));
  p.law = static_cast<charline::DistributionLaw>(r.choice(e, "law", path, law_names));
  p.target_points = r.integer(e, "target_points", path);
  p.limiting_points = r.integer(e, "limiting_points", path);
  p.tangency = static_cast<Tangency>(r.choice(e, "tangency", path, tangency_names));
  p.relaxation = r.number(e, "relaxation", path);
  p.adaptive_epsilon = r.number(e, "adaptive_epsilon", path);
  p.max_steps = r.integer(e, "max_steps", path);
  p.knots_auto = r.boolean(e, "knots_auto", path);
  p.sliding = r.boolean(e, "sliding", path);
  p.target_accuracy = r.number(e, "target_accuracy", path);
  p.twist_start = r.number(e, "twist_start", path);
  p.twist_end = r.number(e, "twist_end", path);
  try {
    check_params(p);
  } catch (const Error& error) {
    // check_params names the field as the file does ("relaxation", "targets[1].points").
    const std::string text = error.what();
    const std::size_t colon = text.find(": ");
    r.fail(path + "." + text.substr(0, colon), text.substr(colon + 2));
  }
  return p;
}

Entry read_entry(const JsonFields& r, const Json& e, const std::string& path) {
  Entry entry;
  entry.id = r.integer(e, "id", path);
  if (entry.id < 1) r.fail(path + ".id", "entry ids start at 1");
  entry.kind = r.choice(e, "kind", path, kind_names) == 0 ? EntryKind::character_line : EntryKind::control_point_move;
  entry.suppressed = r.boolean(e, "suppressed", path);
  if (entry.kind == EntryKind::character_line) {
    entry.params = read_charline(r, e, path);
    return entry;
  }
  const Json& index = r.member(e, "control_point", path);
  const std::string field = path + ".control_point";
  if (!index.is_array() || index.size() != 2) r.fail(field, "expected [i, j]");
  entry.i = r.integer(index[0], field + "[0]");
  entry.j = r.integer(index[1], field + "[1]");
  if (entry.i < 0) r.fail(field + "[0]", "must not be negative");
  if (entry.j < 0) r.fail(field + "[1]", "must not be negative");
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
  std::vector<Entry> entries = io::read_entries<Entry>(r, doc, next_id, read_entry);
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
