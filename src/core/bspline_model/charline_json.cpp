// A recorded character line's fields in a model file, shared by the B-spline and the surface model files.
#include "core/bspline_model/charline_json.h"

#include <vector>

#include "core/error.h"
#include "core/error_text.h"

namespace linea::bspline_model {
namespace {

using io::Json;
using io::JsonFields;

const std::vector<std::string> law_names = {"uniform", "arclength", "curvature"};
const std::vector<std::string> tangency_names = {"none", "target", "limiting", "both"};

Json points_json(const std::vector<Vec3>& points) {
  Json out = Json::array();
  for (const Vec3& p : points) out.push_back(Json::array({p[0], p[1], p[2]}));
  return out;
}

}  // namespace

void add_charline_fields(Json& out, const CharlineParams& p) {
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
}

CharlineParams read_charline_fields(const JsonFields& r, const Json& e, const std::string& path) {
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
    r.fail(path + "." + message_parameter(text), message_sentence(text));
  }
  return p;
}

}  // namespace linea::bspline_model
