// `linea edit MODEL --feature N --set key=value ... [--suppress|--unsuppress|--delete] -o MODEL2`.
#include <linea/linea.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bspline_edit.h"
#include "charline_edit_spec.h"
#include "command.h"
#include "edit_settings.h"
#include "model_kind.h"
#include "model_files.h"
#include "sweep_names.h"
#include "sweep_spec.h"
#include "sweep_text.h"

namespace linea_cli {
namespace {

constexpr int exit_invalid = 1;  // the library refused the edit (as `linea sweep` does)

// The keys are the `linea sweep` option names without dashes; '_' may stand for '-'.
const std::vector<std::string>& edit_keys() {
  static const std::vector<std::string> keys{
      "class", "directrix", "directrix-curve", "snap-tolerance", "closed", "section", "section-kind",
      "closed-section", "behaviour", "k", "k0", "k1", "portion", "alpha", "no-width-scaling",
      "no-height-scaling", "level", "crease"};
  return keys;
}

// The stored parameters of the feature, copied into owned arrays.
SweepSpec spec_of(linea_surface surface, std::size_t index) {
  linea_sweep_params p;
  check(linea_surface_feature_params(surface, index, &p), "--feature");
  SweepSpec spec;
  spec.scalars = p;
  spec.section_points.assign(p.section_points, p.section_points + 3 * p.section_point_count);
  spec.directrix.assign(p.directrix, p.directrix + p.directrix_count);
  spec.directrix_curve.assign(p.directrix_curve, p.directrix_curve + 3 * p.directrix_curve_count);
  spec.portions.assign(p.portions, p.portions + p.portion_count);
  return spec;
}

// Applies one "key=value"; throws std::invalid_argument naming the key.
void apply_setting(SweepSpec& spec, const std::string& setting, bool& portions_reset) {
  const auto equals = setting.find('=');
  if (equals == std::string::npos) throw std::invalid_argument("--set: write key=value, not '" + setting + "'");
  const std::string key = canonical_key(setting.substr(0, equals)), value = setting.substr(equals + 1);
  linea_sweep_params& p = spec.scalars;
  if (key == "class") {
    p.feature_class = parse_name(key, value, feature_class_names());
  } else if (key == "directrix") {
    spec.directrix = parse_indices(value);
    spec.directrix_curve.clear();
  } else if (key == "directrix-curve") {
    spec.directrix_curve = parse_points(value, 2);
    spec.directrix.clear();
  } else if (key == "snap-tolerance") {
    p.snap_tolerance = parse_number(key, value);
  } else if (key == "closed") {
    p.directrix_closed = parse_bool(key, value) ? 1 : 0;
  } else if (key == "section") {
    spec.section_points = parse_points(value, 2);
  } else if (key == "section-kind") {
    p.section_kind = parse_name(key, value, section_kind_names());
  } else if (key == "closed-section") {
    p.section_closed = parse_bool(key, value) ? 1 : 0;
  } else if (key == "behaviour") {
    p.behaviour = parse_name(key, value, behaviour_names());
  } else if (key == "k") {
    p.k = parse_number(key, value);
  } else if (key == "k0") {
    p.k0 = parse_number(key, value);
  } else if (key == "k1") {
    p.k1 = parse_number(key, value);
  } else if (key == "portion") {
    if (!portions_reset) spec.portions.clear();  // the first portion= replaces the stored list
    portions_reset = true;
    spec.portions.push_back(parse_portion(value));
  } else if (key == "alpha") {
    p.alpha = parse_number(key, value);
  } else if (key == "no-width-scaling") {
    p.scale_width = parse_bool(key, value) ? 0 : 1;
  } else if (key == "no-height-scaling") {
    p.scale_height = parse_bool(key, value) ? 0 : 1;
  } else if (key == "level") {
    p.insertion_level = static_cast<int32_t>(parse_number(key, value));
  } else if (key == "crease") {
    p.crease_sharpness = parse_number(key, value);
  } else {
    std::string list;
    for (const auto& k : edit_keys()) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument("--set: unknown key '" + key + "' (expected one of: " + list + ")");
  }
}

// Prints a refused edit's diagnostics; the exit status of `linea edit`.
int refused(const ModelEdit& o, linea_diagnostics list) {
  const std::vector<SweepDiagnostic> found = diagnostics_of(list);
  const std::size_t count = found.size();
  linea_diagnostics_release(list);
  print_diagnostics(std::cerr, found);
  std::cerr << "linea: error: feature " << o.feature << " was not changed (" << count
            << (count == 1 ? " check" : " checks") << " failed); " << o.output << " was not written" << std::endl;
  return exit_invalid;
}

bool is_character_line(linea_surface s, std::size_t index) {
  linea_feature_info info;
  std::memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  check(linea_surface_feature_info(s, index, &info), "--feature");
  return info.kind == LINEA_HISTORY_CHARACTER_LINE;
}

// A sweep's settings; returns the exit status (0: changed).
int edit_sweep(linea_surface s, const ModelEdit& o) {
  for (const std::string& setting : o.sets) {
    const std::string key = canonical_key(setting.substr(0, setting.find('=')));
    const auto& keys = edit_keys();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      throw std::invalid_argument("--set: unknown key '" + key + "' for a sweep feature");
  }
  SweepSpec spec = spec_of(s, o.feature);
  bool portions_reset = false;
  for (const std::string& setting : o.sets) apply_setting(spec, setting, portions_reset);
  const linea_sweep_params params = spec.params();
  linea_diagnostics list = nullptr;
  const linea_status status = linea_surface_feature_set_params(s, o.feature, &params, &list);
  if (status == LINEA_ERROR_INVALID_ARGUMENT && list != nullptr) return refused(o, list);
  linea_diagnostics_release(list);
  check(status, "--set");
  return 0;
}

// A character line's settings (the `linea charline` keys, as on a B-spline model).
int edit_character_line(linea_surface s, const ModelEdit& o) {
  linea_charline_params stored;
  check(linea_surface_feature_charline_params(s, o.feature, &stored), "--feature");
  CharlineSpec spec = charline_spec_of(stored);
  apply_charline_settings(spec, o.sets);
  const linea_charline_params params = spec.params();
  linea_diagnostics list = nullptr;
  const linea_status status = linea_surface_feature_set_charline_params(s, o.feature, &params, nullptr, &list);
  if (status == LINEA_ERROR_INVALID_ARGUMENT && list != nullptr) return refused(o, list);
  linea_diagnostics_release(list);
  check(status, "--set");
  return 0;
}

int run_edit(const ModelEdit& o) {
  if (model_kind(o.model) == ModelKind::bspline)
    return run_bspline_edit(o);
  const SurfaceHandle surface = open_surface(o.model);
  linea_surface s = surface.get();
  if (!o.sets.empty()) {
    const int status = is_character_line(s, o.feature) ? edit_character_line(s, o) : edit_sweep(s, o);
    if (status != 0) return status;
    print_settings_changed(std::cout, o);
  }
  apply_history_flags(s, o, linea_surface_feature_suppress, linea_surface_feature_delete);
  warn_failed(std::cerr, read_history(s));
  save_model(s, o.output);
  std::cout << "wrote " << o.output << '\n';
  return 0;
}

}  // namespace

Command register_edit_command(CLI::App& parent) {
  auto o = std::make_shared<ModelEdit>();
  CLI::App* app = parent.add_subcommand(
      "edit", "Change, suppress or delete a feature of a model file; later features are rebuilt");
  app->add_option("MODEL", o->model, "Model file (.json)")->required();
  app->add_option("-o,--output", o->output, "The edited model file (.json)")->required();
  app->add_option("--feature", o->feature, "The feature to edit (0 is the first)")->required();
  app->add_option("--set", o->sets,
                  "key=value with the keys of `linea sweep` without dashes (k, k0, k1, class, "
                  "behaviour, section, directrix, level, crease, ...), or for a character line "
                  "those of `linea charline` (target, limiting, law, points, "
                  "tangency, relax, adaptive, knots, ...); repeat as needed")
      ->check([](const std::string& setting) -> std::string {
        if (setting.find('=') == std::string::npos) return "write key=value, not '" + setting + "'";
        const std::string key = canonical_key(setting.substr(0, setting.find('=')));
        const auto& keys = edit_keys();
        const auto& charline_keys = charline_edit_keys();
        if (std::find(keys.begin(), keys.end(), key) == keys.end() &&
            std::find(charline_keys.begin(), charline_keys.end(), key) == charline_keys.end())
          return "unknown key '" + key + "'";
        return {};
      });
  auto* suppress = app->add_flag("--suppress", o->suppress, "Suppress the feature (kept in the history)");
  auto* unsuppress = app->add_flag("--unsuppress", o->unsuppress, "Restore a suppressed feature");
  auto* remove = app->add_flag("--delete", o->remove, "Delete the feature from the history");
  suppress->excludes(unsuppress)->excludes(remove);
  unsuppress->excludes(remove);
  app->callback([o] {
    if (o->sets.empty() && !o->suppress && !o->unsuppress && !o->remove)
      throw CLI::ValidationError("--set", "give at least one --set, or --suppress, --unsuppress or --delete");
    if (!is_model_path(o->output)) throw CLI::ValidationError("--output", "a model file ends in .json");
  });
  return Command{app, [o] { return run_edit(*o); }};
}

}  // namespace linea_cli
