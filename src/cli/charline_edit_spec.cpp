// A character line's params with arrays of its own, and the `linea edit` keys that change them.
#include "charline_edit_spec.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "edit_settings.h"
#include "sweep_text.h"

namespace linea_cli {

linea_charline_params CharlineSpec::params() {
  linea_charline_params p = scalars;
  extra_targets.clear();
  extra_limiting.clear();
  const auto initial_of = [&](std::size_t k) -> const std::vector<double>* {
    return k < initials.size() && !initials[k].empty() ? &initials[k] : nullptr;
  };
  p.target = targets[0].data();
  p.target_count = targets[0].size() / 3;
  p.initial = initial_of(0) ? initial_of(0)->data() : nullptr;
  p.initial_count = initial_of(0) ? initial_of(0)->size() / 3 : 0;
  for (std::size_t k = 1; k < targets.size(); ++k)
    extra_targets.push_back({targets[k].data(), targets[k].size() / 3, initial_of(k) ? initial_of(k)->data() : nullptr,
                             initial_of(k) ? initial_of(k)->size() / 3 : 0});
  p.extra_targets = extra_targets.empty() ? nullptr : extra_targets.data();
  p.extra_target_count = extra_targets.size();
  p.limiting = limiting[0].data();
  p.limiting_count = limiting[0].size() / 3;
  for (std::size_t k = 1; k < limiting.size(); ++k) extra_limiting.push_back({limiting[k].data(), limiting[k].size() / 3});
  p.extra_limiting = extra_limiting.empty() ? nullptr : extra_limiting.data();
  p.extra_limiting_count = extra_limiting.size();
  return p;
}

CharlineSpec charline_spec_of(const linea_charline_params& p) {
  CharlineSpec spec;
  spec.scalars = p;
  spec.targets.emplace_back(p.target, p.target + 3 * p.target_count);
  spec.initials.emplace_back(p.initial, p.initial + 3 * p.initial_count);
  for (std::size_t k = 0; k < p.extra_target_count; ++k) {
    const linea_charline_target& t = p.extra_targets[k];
    spec.targets.emplace_back(t.points, t.points + 3 * t.count);
    spec.initials.emplace_back(t.initial, t.initial + 3 * t.initial_count);
  }
  spec.limiting.emplace_back(p.limiting, p.limiting + 3 * p.limiting_count);
  for (std::size_t k = 0; k < p.extra_limiting_count; ++k)
    spec.limiting.emplace_back(p.extra_limiting[k].points, p.extra_limiting[k].points + 3 * p.extra_limiting[k].count);
  return spec;
}

namespace {

// A character line's numbers must be finite ("inf" and "nan" are refused as not numbers).
double parse_finite(const std::string& key, const std::string& value) {
  const double x = parse_number(key, value);
  if (!std::isfinite(x)) throw std::invalid_argument(key + ": '" + value + "' is not a number");
  return x;
}

int32_t parse_count(const std::string& key, const std::string& value) {
  const double x = parse_finite(key, value);
  if (x != std::floor(x) || std::abs(x) > 1e9) throw std::invalid_argument(key + ": '" + value + "' is not a whole number");
  return static_cast<int32_t>(x);
}

// Repeated list keys (target, initial, limiting): the first one replaces the stored list.
struct Resets {
  bool targets = false, initials = false, limiting = false;
};

void apply_setting(CharlineSpec& spec, const std::string& setting, Resets& resets) {
  const auto equals = setting.find('=');
  if (equals == std::string::npos) throw std::invalid_argument("--set: write key=value, not '" + setting + "'");
  const std::string key = canonical_key(setting.substr(0, equals)), value = setting.substr(equals + 1);
  linea_charline_params& p = spec.scalars;
  if (key == "target") {
    if (!resets.targets) spec.targets.clear();
    resets.targets = true;
    spec.targets.push_back(parse_points(value, 2));
  } else if (key == "initial") {
    if (!resets.initials) spec.initials.clear();
    resets.initials = true;
    spec.initials.push_back(parse_points(value, 2));
  } else if (key == "limiting") {
    if (!resets.limiting) spec.limiting.clear();
    resets.limiting = true;
    spec.limiting.push_back(parse_points(value, 4));
  } else if (key == "law") {
    p.law = parse_name(key, value, std::map<std::string, linea_charline_law>{
                                       {"uniform", LINEA_CHARLINE_LAW_UNIFORM},
                                       {"arclength", LINEA_CHARLINE_LAW_ARC_LENGTH},
                                       {"curvature", LINEA_CHARLINE_LAW_CURVATURE}});
  } else if (key == "points") {
    p.target_points = parse_count(key, value);
    p.target_accuracy = 0.0;  // a count instead of an accuracy
  } else if (key == "accuracy") {
    p.target_accuracy = parse_finite(key, value);
  } else if (key == "sliding") {
    p.sliding = parse_bool(key, value) ? 1 : 0;
  } else if (key == "twist") {
    const auto comma = value.find(',');
    if (comma == std::string::npos) throw std::invalid_argument(key + ": write A0,A1 (degrees), not '" + value + "'");
    p.twist_start = parse_finite(key, value.substr(0, comma));
    p.twist_end = parse_finite(key, value.substr(comma + 1));
  } else if (key == "limiting-points") {
    p.limiting_points = parse_count(key, value);
  } else if (key == "tangency") {
    p.tangency = parse_name(key, value, std::map<std::string, linea_charline_tangency>{
                                            {"none", LINEA_CHARLINE_TANGENCY_NONE},
                                            {"target", LINEA_CHARLINE_TANGENCY_TARGET},
                                            {"limiting", LINEA_CHARLINE_TANGENCY_LIMITING},
                                            {"both", LINEA_CHARLINE_TANGENCY_BOTH}});
  } else if (key == "relax") {
    p.relaxation = parse_finite(key, value);
  } else if (key == "adaptive") {
    p.adaptive_epsilon = parse_finite(key, value);
  } else if (key == "max-steps") {
    p.max_steps = parse_count(key, value);
  } else if (key == "knots") {
    p.knots_auto = parse_name(key, value, std::map<std::string, int32_t>{{"auto", 1}, {"off", 0}});
  } else {
    std::string list;
    for (const auto& k : charline_edit_keys()) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument("--set: unknown key '" + key + "' for a character line (expected one of: " + list + ")");
  }
}

}  // namespace

const std::vector<std::string>& charline_edit_keys() {
  static const std::vector<std::string> keys{"target", "initial", "limiting", "law", "points", "accuracy",
                                             "sliding", "twist", "limiting-points", "tangency", "relax",
                                             "adaptive", "max-steps", "knots"};
  return keys;
}

void apply_charline_settings(CharlineSpec& spec, const std::vector<std::string>& sets) {
  Resets resets;
  for (const std::string& setting : sets) apply_setting(spec, setting, resets);
  if (spec.initials.size() > spec.targets.size())
    throw std::invalid_argument("initial: " + std::to_string(spec.initials.size()) + " initial lines for " +
                                std::to_string(spec.targets.size()) + " target lines");
}

}  // namespace linea_cli
